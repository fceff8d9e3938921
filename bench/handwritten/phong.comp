#version 450
// The scene of studio_4.json (1 directional + 4 point lights, shininess 32)
// lit the way one writes Phong by hand: the builtin normalize, reflect and
// pow, attenuation lit / dot(d, d), the constants as the scene gives them.
// bench_handwritten times it against phongc's probe of the same scene, so it
// keeps phongc's probe interface (common/probe_abi.h: local size 64, samples
// at binding 0, colours at binding 1, the count as a push constant).
//
// bench_handwritten inserts `#define PHONG_FP64` after #version for the fp64
// variant (every type in double; glslang holds literals in double, so
// dvec3(0.7) is the double nearest 0.7, which the oracle check confirms) and
// `#define PHONG_POWER_BY_SQUARING` to take x^32 as five squarings, as fp64
// must: GLSL's pow takes no doubles.
#ifdef PHONG_FP64
#define real double
#define vec dvec3
#define color_type dvec4
#define PHONG_POWER_BY_SQUARING
#else
#define real float
#define vec vec3
#define color_type vec4
#endif

layout(local_size_x = 64) in;

struct Sample {
    vec4 position;
    vec4 normal;
    vec4 color;
};

layout(std430, set = 0, binding = 0) readonly buffer Samples {
    Sample samples[];
};

layout(std430, set = 0, binding = 1) writeonly buffer Colors {
    color_type colors[];
};

layout(push_constant) uniform Probe {
    uint count;
};

const vec camera = vec(0.0, 1.5, 5.0);
const vec ambient = vec(0.2, 0.2, 0.3) * vec(0.05);
const vec material_diffuse = vec(0.7, 0.6, 0.5);
const vec material_specular = vec(0.5, 0.5, 0.4);

const vec sun_direction = vec(-1.0, -2.0, -1.0);
const vec sun_diffuse = vec(0.8);
const vec sun_specular = vec(0.6);

const int point_count = 4;
const vec point_position[point_count] = vec[](
    vec(2.5, 0.5, 0.0), vec(0.0, -0.5, 2.5), vec(-2.5, 0.5, 0.0),
    vec(0.0, 1.0, -2.5));
const vec point_diffuse[point_count] = vec[](
    vec(2.0, 1.5, 1.0), vec(1.0, 2.0, 1.5), vec(1.5, 1.0, 2.0), vec(1.0));
const vec point_specular[point_count] = vec[](
    vec(1.0), vec(1.0, 0.8, 0.6), vec(0.6, 0.8, 1.0), vec(0.5));

real specular_power(real x) {
#ifdef PHONG_POWER_BY_SQUARING
    real x2 = x * x;
    real x4 = x2 * x2;
    real x8 = x4 * x4;
    real x16 = x8 * x8;
    return x16 * x16;
#else
    return pow(x, 32.0);
#endif
}

vec phong(vec S, vec N, vec V, vec diffuse, vec specular) {
    vec R = reflect(-S, N);
    return material_diffuse * diffuse * max(dot(S, N), real(0)) +
           material_specular * specular * specular_power(max(dot(R, V), real(0)));
}

vec shade(vec position, vec normal) {
    vec N = normalize(normal);
    vec V = normalize(camera - position);
    vec I = ambient;
    I += phong(normalize(-sun_direction), N, V, sun_diffuse, sun_specular);
    for (int i = 0; i < point_count; ++i) {
        vec d = point_position[i] - position;
        I += phong(normalize(d), N, V, point_diffuse[i], point_specular[i]) / dot(d, d);
    }
    return I;
}

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= count) {
        return;
    }
    Sample s = samples[i];
    colors[i] = color_type(shade(vec(s.position.xyz), vec(s.normal.xyz)), 1.0);
}
