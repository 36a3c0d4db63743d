#include <cmath>
#include <vector>

#include <facet/render/ConcentricDisk.hpp>
#include <facet/render/LensAccumulation.hpp>
#include <facet/render/Renderer.hpp>

namespace facet::render {

vec2 concentricLensPoint(int i, int j, int grid) {
    return vec2(concentricDisk((i + 0.5) / grid, (j + 0.5) / grid));
}

RenderWorld lensView(const RenderWorld& world, vec2 lensPoint) {
    RenderWorld view = world;
    view.camera.lensRadius = 0.0f;
    // The camera moves to the lens point: in camera-relative render space the scene moves the other way.
    const vec3 offset = glm::transpose(glm::mat3(world.camera.view)) * vec3(lensPoint, 0.0f);
    for (mat4& m : view.draws.model) m[3] -= vec4(offset, 0.0f);
    for (RenderLight& l : view.lights) l.position -= offset;
    view.origin += offset;
    // ndc += lens * P / focus, so that points on the focus plane keep their pixel.
    const float focus = std::max(world.camera.focusDistance, 1e-6f);
    view.camera.projection[2][0] -= lensPoint.x * world.camera.projection[0][0] / focus;
    view.camera.projection[2][1] -= lensPoint.y * world.camera.projection[1][1] / focus;
    return view;
}

core::Expected<content::ImageRgbaF> accumulateThinLens(Renderer& renderer, const RenderWorld& world, const content::AssetCache& assets,
                                                       int grid) {
    if (!world.sdf.empty())
        return std::unexpected(core::Error{"", "lens accumulation",
                                           "the scene has SDF shapes, which lens views do not move yet (meshes and lights only)"});
    if (!(world.camera.lensRadius > 0.0f)) grid = 1;
    grid = std::max(grid, 1);
    std::vector<double> sum;
    content::ImageRgbaF mean;
    for (int j = 0; j < grid; ++j)
        for (int i = 0; i < grid; ++i) {
            const vec2 lens = grid == 1 ? vec2(0.0f) : concentricLensPoint(i, j, grid) * world.camera.lensRadius;
            if (auto stats = renderer.render(lensView(world, lens), assets); !stats) return std::unexpected(stats.error());
            content::ImageRgbaF frame = renderer.readHdr();
            if (sum.empty()) {
                sum.assign(frame.pixels.size(), 0.0);
                mean = frame;
            }
            for (std::size_t k = 0; k < sum.size() && k < frame.pixels.size(); ++k) sum[k] += double(frame.pixels[k]);
        }
    const double n = double(grid) * double(grid);
    for (std::size_t k = 0; k < sum.size(); ++k) mean.pixels[k] = float(sum[k] / n);
    return mean;
}

}  // namespace facet::render
