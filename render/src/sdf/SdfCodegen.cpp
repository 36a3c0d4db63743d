#include <string_view>
#include <vector>

#include "SdfCodegen.hpp"

namespace facet::render::sdf {

namespace {
// "d" + std::to_string(n) through operator+(const char*, string&&) trips GCC 12's false -Wrestrict positive at
// -O3 (GCC bug 105329); appending to a named string does not.
std::string numbered(std::string_view prefix, std::size_t n) {
    std::string name(prefix);
    name += std::to_string(n);
    return name;
}
}  // namespace

std::string generateDistanceFunction(const SdfScene& scene) {
    std::string out;
    for (std::size_t r = 0; r < scene.roots.size(); ++r) {
        const GpuSdfRoot& root = scene.roots[r];
        out += "float sdfRoot" + std::to_string(r) + "(vec3 p0) { float w; ";
        std::vector<int> stack;   // variable numbers of the distances on the stack
        std::vector<int> points{0};
        int distances = 0, pointCount = 1;
        for (std::uint32_t i = root.program.x; i < root.program.x + root.program.y; ++i) {
            const glm::uvec2 ins = scene.program[i];
            const GpuSdfNode& n = scene.nodes[ins.y];
            const std::string node = "sdfNodes[" + std::to_string(ins.y) + "]";
            const std::string p = numbered("p", std::size_t(points.back()));
            if (ins.x == kSdfLeaf) {
                const int d = distances++;
                std::string local = "(" + node + ".toLocal * vec4(" + p + ", 1.0)).xyz";
                if (n.info.z != 0u) local = "sdfRepeat(" + local + ", " + node + ".repeat.xyz, " + node + ".info.z)";
                out += "float d" + std::to_string(d) + " = sdfPrimitive(" + std::to_string(n.info.x) + "u, " + local + ", " + node +
                       ".params.xyz, " + node + ".params.w) * " + node + ".repeat.w; ";
                stack.push_back(d);
            } else if (ins.x == kSdfCombine) {
                const int b = stack.back();
                stack.pop_back();
                const std::string a = numbered("d", std::size_t(stack.back()));
                out += a + " = sdfCombine(" + std::to_string(n.info.x - kSdfOperationBase) + "u, " + a + ", d" + std::to_string(b) +
                       ", " + node + ".params.x, w); ";
            } else if (ins.x == kSdfPushPoint) {
                const int q = pointCount++;
                out += "vec3 p" + std::to_string(q) + " = sdfFoldPoint(" + node + ", " + p + "); ";
                points.push_back(q);
            } else {
                points.pop_back();
            }
        }
        out += "return " + (stack.empty() ? std::string("3.0e38") : numbered("d", std::size_t(stack.front()))) + "; } ";
    }
    out += "float sdfDistance(uint r, vec3 p) { ";
    for (std::size_t r = 0; r < scene.roots.size(); ++r)
        out += "if (r == " + std::to_string(r) + "u) return sdfRoot" + std::to_string(r) + "(p); ";
    out += "return 3.0e38; }";
    return out;
}

}  // namespace facet::render::sdf
