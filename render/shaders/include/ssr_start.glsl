// Which pixel a reflection ray starts from, shared by ssr/trace.frag and ssr/resolve.frag. At full resolution
// every pixel traces its own ray. At half resolution one pixel of each 2x2 block does: the lower-left one, or
// with jitter one picked per block by a hash, so that the half-pixel bias of always starting from the same
// corner (a mirror's reflected edges moved by up to 0.83 px) becomes noise that the resolve's filter removes.
// `shift` is the resolution shift (0 full, 1 half), `jitter` 0 or 1.
ivec2 ssrStartPixel(ivec2 block, int shift, int jitter) {
    if (shift == 0) return block;
    ivec2 offset = ivec2(0);
    if (jitter != 0) {
        // A small integer hash of the block (Wang-style mixing): uncorrelated neighbours, the same every frame.
        uint h = uint(block.x) * 0x8da6b343u ^ uint(block.y) * 0xd8163841u;
        h ^= h >> 13;
        h *= 0x27d4eb2du;
        h ^= h >> 15;
        offset = ivec2(int(h & 1u), int((h >> 1) & 1u));
    }
    return (block << shift) + offset;
}
