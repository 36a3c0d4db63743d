// How far (uv) what this pixel shows moved since the previous frame, both positions without the jitter, alpha
// 1: a moving mesh's own motion, which the resolve uses instead of reprojecting the pixel's depth.
in vec4 vPreviousClip;
in vec4 vCurrentClip;
layout(location = 0) out vec4 outMotion;

void main() {
    outMotion = vec4((vPreviousClip.xy / vPreviousClip.w - vCurrentClip.xy / vCurrentClip.w) * 0.5, 0.0, 1.0);
}
