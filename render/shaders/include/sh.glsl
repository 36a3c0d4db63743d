// Real spherical harmonics to band 2 (9 coefficients) with the normalisation constants of Ramamoorthi and
// Hanrahan 2001, "An Efficient Representation for Irradiance Environment Maps", eq. 3. Coefficients arrive
// already convolved with the clamped cosine (A0 = pi, A1 = 2pi/3, A2 = pi/4) and windowed on the CPU, so
// shIrradiance() returns irradiance E(n) in the environment's units (divide by pi for Lambert radiance).
void shBasis(vec3 d, out float y[9]) {
    y[0] = 0.282095;
    y[1] = 0.488603 * d.y;
    y[2] = 0.488603 * d.z;
    y[3] = 0.488603 * d.x;
    y[4] = 1.092548 * d.x * d.y;
    y[5] = 1.092548 * d.y * d.z;
    y[6] = 0.315392 * (3.0 * d.z * d.z - 1.0);
    y[7] = 1.092548 * d.x * d.z;
    y[8] = 0.546274 * (d.x * d.x - d.y * d.y);
}

vec3 shIrradiance(vec3 n, vec4 coefficients[9]) {
    float y[9];
    shBasis(n, y);
    vec3 e = vec3(0.0);
    for (int i = 0; i < 9; ++i) e += coefficients[i].rgb * y[i];
    return max(e, vec3(0.0));
}
