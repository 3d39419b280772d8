// The camera of docs/rendering.md ("Camera"): the ray of an image point and the slab clip of a
// ray to the bbox. C++ twin: host/render/camera.hpp / camera.cpp. The host builds the Camera
// there and uploads its fields as these uniforms (u_<field> for Camera::<field>_).

// A ray o + t v (v unit length).
struct Ray {
    vec3 origin;
    vec3 direction;
};

uniform int u_width;
uniform int u_height;
uniform vec3 u_box_min;
uniform vec3 u_box_max;
// Bbox centre c and diagonal length D.
uniform vec3 u_centre;
uniform float u_diagonal;
// View frame: back points from the centre towards the viewer, forward = -back.
uniform vec3 u_right;
uniform vec3 u_up;
uniform vec3 u_forward;
uniform vec3 u_back;
uniform bool u_perspective;
// Orthographic: image-plane offsets of the left and top edges along right / up, the pixel size
// s and the start offset b along back (all in model units).
uniform float u_left;
uniform float u_top;
uniform float u_pixel_size;
uniform float u_start_back;
// Perspective: eye position and tan(FOV / 2).
uniform vec3 u_eye;
uniform float u_tan_half_fov;

// The ray of image point (px, py) in pixel units (x right, y down, pixel (i, j) has its centre
// at (i + 0.5, j + 0.5)).
Ray ray_at(float px, float py) {
    Ray ray;
    if (u_perspective) {
        float aspect = float(u_width) / float(u_height);
        float a = (2.0 * px / float(u_width) - 1.0) * u_tan_half_fov * aspect;
        float b = (1.0 - 2.0 * py / float(u_height)) * u_tan_half_fov;
        ray.origin = u_eye;
        ray.direction = normalize(u_forward + u_right * a + u_up * b);
        return ray;
    }
    ray.origin = u_centre + u_right * (u_left + px * u_pixel_size) +
                 u_up * (u_top - py * u_pixel_size) + u_back * u_start_back;
    ray.direction = u_forward;
    return ray;
}

// The image point (pixel units, as ray_at takes them) that world point q projects to;
// perspective: q must lie in front of the eye.
vec2 image_point(vec3 q) {
    if (u_perspective) {
        vec3 d = q - u_eye;
        float z = dot(d, u_forward);
        float aspect = float(u_width) / float(u_height);
        float a = dot(d, u_right) / z;
        float b = dot(d, u_up) / z;
        return vec2((a / (u_tan_half_fov * aspect) + 1.0) * 0.5 * float(u_width),
                    (1.0 - b / u_tan_half_fov) * 0.5 * float(u_height));
    }
    vec3 d = q - u_centre;
    return vec2((dot(d, u_right) - u_left) / u_pixel_size,
                (u_top - dot(d, u_up)) / u_pixel_size);
}

// Clips ray to the box [box_min, box_max] (slab test). On success returns true with the
// parameter interval [t0, t1] (t0 >= 0) and entry_normal, the outward normal of the box face
// the ray enters through (-direction when the origin is already inside). Returns false when the
// ray misses the box.
bool clip_to_box(Ray ray, vec3 box_min, vec3 box_max, out float t0, out float t1,
                 out vec3 entry_normal) {
    float t_near = -uintBitsToFloat(0x7F800000u); // -infinity
    float t_far = uintBitsToFloat(0x7F800000u);
    entry_normal = -ray.direction;
    t0 = 0.0;
    t1 = 0.0;
    for (int axis = 0; axis < 3; ++axis) {
        float o = ray.origin[axis];
        float d = ray.direction[axis];
        if (d == 0.0) {
            // Parallel to this slab: inside it for every t, or never.
            if (o < box_min[axis] || o > box_max[axis]) {
                return false;
            }
            continue;
        }
        // Moving up the axis the ray enters through the min face (outward normal -e_axis).
        float t_enter = ((d > 0.0 ? box_min[axis] : box_max[axis]) - o) / d;
        float t_exit = ((d > 0.0 ? box_max[axis] : box_min[axis]) - o) / d;
        if (t_enter > t_near) {
            t_near = t_enter;
            entry_normal = vec3(0.0);
            entry_normal[axis] = (d > 0.0) ? -1.0 : 1.0;
        }
        t_far = min(t_far, t_exit);
    }
    if (t_near < 0.0) {
        // The origin is inside the box.
        t_near = 0.0;
        entry_normal = -ray.direction;
    }
    t0 = t_near;
    t1 = t_far;
    return t0 <= t1;
}
