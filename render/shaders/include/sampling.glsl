// Low-discrepancy sampling shared by the IBL bakes.

// Hammersley point i of n: (i / n, radical inverse of i in base 2).
vec2 hammersley(uint i, uint n) {
    uint bits = bitfieldReverse(i);
    return vec2((float(i) + 0.5) / float(n), float(bits) * 2.3283064365386963e-10);
}

// GGX half vector around +Z for uniform xi (Walter et al. 2007, eq. 35-36), in tangent space.
vec3 importanceSampleGgx(vec2 xi, float alpha) {
    float cosTheta = sqrt((1.0 - xi.x) / (1.0 + (alpha * alpha - 1.0) * xi.x));
    float sinTheta = sqrt(max(1.0 - cosTheta * cosTheta, 0.0));
    float phi = 2.0 * 3.14159265358979 * xi.y;
    return vec3(sinTheta * cos(phi), sinTheta * sin(phi), cosTheta);
}

// An orthonormal basis around n (Duff et al. 2017, "Building an Orthonormal Basis, Revisited").
mat3 basisAround(vec3 n) {
    float s = n.z >= 0.0 ? 1.0 : -1.0;
    float a = -1.0 / (s + n.z);
    float b = n.x * n.y * a;
    vec3 t = vec3(1.0 + s * n.x * n.x * a, s * b, -s * n.x);
    vec3 bt = vec3(b, s + n.y * n.y * a, -n.y);
    return mat3(t, bt, n);
}

// GGX visible normal around +Z for view v (tangent space) and uniform xi (Heitz 2018, "Sampling the GGX
// Distribution of Visible Normals", listing 1). Every sample faces the viewer, so estimates converge far faster
// than NDF sampling at grazing n.v.
vec3 sampleVisibleNormalGgx(vec2 xi, vec3 v, float alpha) {
    vec3 vh = normalize(vec3(alpha * v.x, alpha * v.y, v.z));
    float lensq = vh.x * vh.x + vh.y * vh.y;
    vec3 t1 = lensq > 0.0 ? vec3(-vh.y, vh.x, 0.0) * inversesqrt(lensq) : vec3(1.0, 0.0, 0.0);
    vec3 t2 = cross(vh, t1);
    float r = sqrt(xi.x);
    float phi = 2.0 * 3.14159265358979 * xi.y;
    float p1 = r * cos(phi);
    float p2 = r * sin(phi);
    float s = 0.5 * (1.0 + vh.z);
    p2 = (1.0 - s) * sqrt(max(1.0 - p1 * p1, 0.0)) + s * p2;
    vec3 nh = p1 * t1 + p2 * t2 + sqrt(max(0.0, 1.0 - p1 * p1 - p2 * p2)) * vh;
    return normalize(vec3(alpha * nh.x, alpha * nh.y, max(0.0, nh.z)));
}
