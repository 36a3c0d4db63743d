// Octahedral unit-vector encoding (Cigolle et al. 2014, "A Survey of Efficient Representations for Independent
// Unit Vectors", sec. 3.1): the sphere is projected onto the octahedron |x| + |y| + |z| = 1 and the lower half
// folded over the diagonals, giving two values in [0, 1]. Stored in RG16 unorm in the G-buffer.
vec2 signNotZero(vec2 v) { return vec2(v.x >= 0.0 ? 1.0 : -1.0, v.y >= 0.0 ? 1.0 : -1.0); }

vec2 octEncode(vec3 n) {
    vec2 p = n.xy / (abs(n.x) + abs(n.y) + abs(n.z));
    if (n.z < 0.0) p = (1.0 - abs(p.yx)) * signNotZero(p);
    return p * 0.5 + 0.5;
}

vec3 octDecode(vec2 e) {
    vec2 p = e * 2.0 - 1.0;
    vec3 n = vec3(p, 1.0 - abs(p.x) - abs(p.y));
    if (n.z < 0.0) n.xy = (1.0 - abs(n.yx)) * signNotZero(n.xy);
    return normalize(n);
}
