// Cube map texel <-> direction, in GL's face order and orientation (OpenGL 4.5 core spec, table 8.19:
// major axis, then sc/tc per face), and the exact solid angle of a texel.
const int FACE_POS_X = 0, FACE_NEG_X = 1, FACE_POS_Y = 2, FACE_NEG_Y = 3, FACE_POS_Z = 4, FACE_NEG_Z = 5;

// st in [0, 1]^2 across the face (s along the image row, t down the rows, as image load/store addresses them).
vec3 cubeDirection(int face, vec2 st) {
    vec2 ab = st * 2.0 - 1.0;
    vec3 d;
    if (face == FACE_POS_X) d = vec3(1.0, -ab.y, -ab.x);
    else if (face == FACE_NEG_X) d = vec3(-1.0, -ab.y, ab.x);
    else if (face == FACE_POS_Y) d = vec3(ab.x, 1.0, ab.y);
    else if (face == FACE_NEG_Y) d = vec3(ab.x, -1.0, -ab.y);
    else if (face == FACE_POS_Z) d = vec3(ab.x, -ab.y, 1.0);
    else d = vec3(-ab.x, -ab.y, -1.0);
    return normalize(d);
}

// Solid angle subtended by the face-plane rectangle from the origin to (x, y) on the unit-distance face
// (Girard / area-element integral, as used by cubemap filtering tools): atan(x y / sqrt(x^2 + y^2 + 1)).
float cubeAreaElement(float x, float y) { return atan(x * y, sqrt(x * x + y * y + 1.0)); }

float cubeTexelSolidAngle(ivec2 texel, int size) {
    float inv = 1.0 / float(size);
    vec2 lo = vec2(texel) * 2.0 * inv - 1.0;
    vec2 hi = lo + 2.0 * inv;
    return cubeAreaElement(lo.x, lo.y) - cubeAreaElement(lo.x, hi.y) - cubeAreaElement(hi.x, lo.y) +
           cubeAreaElement(hi.x, hi.y);
}
