#pragma once
// The render world's SDF trees for the reference tracer, evaluated in double precision from the compiled
// program (render::SdfScene: extraction output, the same tree the GPU marches) with distance formulas written
// here again in double, not taken from the GPU's maths. A ray is sphere traced per root with unrelaxed steps
// (never past the surface for a distance bound), then the hit is bisected to the surface where the field changes
// sign, so a hit lies within rounding of the true surface rather than within a pixel footprint of it.
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include <facet/render/RenderWorld.hpp>

namespace facet::reference {

struct SdfSurface {
    double distance = 0.0;
    glm::dvec3 position{0.0};
    glm::dvec3 normal{0.0, 0.0, 1.0};  // unit gradient, on the side the ray came from
    bool frontFace = true;             // false when the ray started inside the solid
    std::size_t root = 0;              // which root (SdfScene::roots) the surface belongs to
    glm::dvec3 baseColor{1.0}, emissive{0.0};
    double alpha = 1.0, metallic = 0.0, roughness = 1.0;
};

class SdfField {
public:
    explicit SdfField(const render::SdfScene& scene);
    bool empty() const { return roots_.empty(); }

    // Distance from render-space point p to root `root` (metres; negative inside).
    double distance(std::size_t root, const glm::dvec3& p) const;
    // Nearest SDF surface along origin + t direction (direction unit) for t in (0, maxDistance].
    bool intersect(const glm::dvec3& origin, const glm::dvec3& direction, double maxDistance, SdfSurface& hit) const;
    // Whether a shadow-casting root's surface lies on the segment.
    bool occluded(const glm::dvec3& origin, const glm::dvec3& direction, double maxDistance) const;
    std::size_t rootCount() const { return roots_.size(); }

private:
    struct Node {
        glm::dmat4 toLocal{1.0}, toRender{1.0};
        glm::dvec3 size{0.0}, spacing{0.0};
        glm::uvec3 counts{1u};
        double rounding = 0.0, distanceScale = 1.0, smoothness = 0.0;
        std::uint32_t kind = 0, material = 0;
    };
    struct Material {
        glm::dvec3 baseColor{1.0}, emissive{0.0};
        double alpha = 1.0, metallic = 0.0, roughness = 1.0;
    };
    struct Root {
        glm::dvec3 boundsMin{0.0}, boundsMax{0.0};
        bool unbounded = false, castsShadows = true;
        std::uint32_t first = 0, count = 0;
    };
    template <bool WithMaterial>
    double run(std::size_t root, const glm::dvec3& p, Material* material) const;
    // Distance along the ray to root's surface in (0, maxDistance], or a negative value; `inside`: the ray
    // started inside the solid.
    double march(std::size_t root, const glm::dvec3& origin, const glm::dvec3& direction, double maxDistance, bool& inside) const;
    glm::dvec3 gradient(std::size_t root, const glm::dvec3& p, double h) const;

    std::vector<Node> nodes_;
    std::vector<glm::uvec2> program_;
    std::vector<Root> roots_;
    std::vector<Material> materials_;
};

}  // namespace facet::reference
