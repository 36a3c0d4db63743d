#pragma once
// Camera rays of the render world's camera: a pinhole, or the thin lens (RenderCamera::lensRadius > 0). A thin
// lens sends each ray from a point on the aperture disk through the point of the focus plane the pinhole ray
// meets (Kolb et al. 1995; Pharr et al., PBRT 3rd ed., 6.2.3), so everything at the focus distance stays sharp
// and a point at depth z blurs into a disk of radius lensRadius |z - focus| / z on the focus plane.
#include <algorithm>
#include <cmath>

#include <glm/glm.hpp>

#include <facet/render/ConcentricDisk.hpp>
#include <facet/render/RenderWorld.hpp>

namespace facet::reference {

class CameraRays {
public:
    explicit CameraRays(const render::RenderCamera& camera)
        : toWorld_(glm::transpose(glm::dmat3(camera.view))),
          eye_(camera.position),
          sx_(1.0 / camera.projection[0][0]),
          sy_(1.0 / camera.projection[1][1]),
          lensRadius_(std::max(0.0, double(camera.lensRadius))),
          focusDistance_(std::max(1e-6, double(camera.focusDistance))) {}

    bool thinLens() const { return lensRadius_ > 0.0; }

    // The ray through normalised device coordinates (ndcX, ndcY); u1, u2 in [0, 1) pick the aperture point
    // (unused by a pinhole).
    void ray(double ndcX, double ndcY, double u1, double u2, glm::dvec3& origin, glm::dvec3& direction) const {
        const glm::dvec3 pinhole(ndcX * sx_, ndcY * sy_, -1.0);  // camera space, depth 1
        if (!thinLens()) {
            origin = eye_;
            direction = glm::normalize(toWorld_ * pinhole);
            return;
        }
        const glm::dvec2 lens = render::concentricDisk(u1, u2) * lensRadius_;
        const glm::dvec3 onLens(lens, 0.0), focus = pinhole * focusDistance_;
        origin = eye_ + toWorld_ * onLens;
        direction = glm::normalize(toWorld_ * (focus - onLens));
    }

private:
    glm::dmat3 toWorld_;
    glm::dvec3 eye_;
    double sx_, sy_, lensRadius_, focusDistance_;
};

}  // namespace facet::reference
