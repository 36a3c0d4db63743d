#include <algorithm>
#include <cmath>
#include <cstdlib>

#include <facet/render/internal/shadows/ShadowVolumes.hpp>

namespace facet::render::shadows {

CasterMesh buildCasterMesh(const content::MeshData& mesh, const content::MeshTopology& topology) {
    CasterMesh c;
    c.positions.assign(topology.weldedVertexCount, vec3(0.0f));
    std::vector<bool> seen(topology.weldedVertexCount, false);
    for (std::size_t v = 0; v < mesh.positions.size() && v < topology.weldedVertex.size(); ++v) {
        const std::uint32_t w = topology.weldedVertex[v];
        if (w < seen.size() && !seen[w]) {
            seen[w] = true;
            c.positions[w] = mesh.positions[v];
        }
    }
    const std::size_t triangles = mesh.triangleCount();
    c.triangles.resize(triangles);
    // Planes and validated adjacency are needed only to build the edge list.
    std::vector<vec4> planes(triangles, vec4(0.0f));
    std::vector<std::array<std::uint32_t, 3>> neighbours(
        triangles, {content::MeshTopology::kNone, content::MeshTopology::kNone, content::MeshTopology::kNone});
    for (std::size_t t = 0; t < triangles; ++t) {
        for (int k = 0; k < 3; ++k) c.triangles[t][k] = topology.weldedVertex[mesh.indices[3 * t + k]];
        const auto& tri = c.triangles[t];
        if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2]) continue;  // degenerate: bounds no volume
        const vec3 a = c.positions[tri[0]], b = c.positions[tri[1]], cc = c.positions[tri[2]];
        const vec3 cross = glm::cross(b - a, cc - a);
        const float length = glm::length(cross);
        if (!(length > 0.0f) || !std::isfinite(length)) continue;
        const vec3 n = cross / length;
        planes[t] = vec4(n, -glm::dot(n, a));
        if (mesh.normals.size() == mesh.positions.size()) {
            // How far the vertex normals lean from the face: sin of the largest angle, at most 30 degrees (normals
            // further off are not a smooth surface's, and would exempt triangles that truly shadow themselves).
            float sine = 0.0f;
            for (int k = 0; k < 3; ++k) {
                const vec3 vn = mesh.normals[mesh.indices[3 * t + std::size_t(k)]];
                const float vl = glm::length(vn);
                if (vl > 0.0f) sine = std::max(sine, glm::length(glm::cross(n, vn / vl)) * (glm::dot(n, vn) > 0.0f ? 1.0f : 0.0f));
            }
            if (c.terminatorSine2.empty()) {
                c.terminatorSine2.assign(triangles, 0.0f);
                c.centroidX.assign(triangles, 0.0f);
                c.centroidY.assign(triangles, 0.0f);
                c.centroidZ.assign(triangles, 0.0f);
            }
            const vec3 centroid = (a + b + cc) / 3.0f;
            c.terminatorSine2[t] = std::min(sine, 0.5f) * std::min(sine, 0.5f);
            c.centroidX[t] = centroid.x;
            c.centroidY[t] = centroid.y;
            c.centroidZ[t] = centroid.z;
        }
        if (t < topology.neighbours.size()) neighbours[t] = topology.neighbours[t];
    }
    // Keep only adjacency that is symmetric and joins the edge in opposite directions (consistent winding):
    // extraction cancels a shared edge's quads on that assumption. Anything else is treated as a boundary,
    // which is always correct (one quad per triangle), only more fill.
    auto matches = [&](std::uint32_t t, int k, std::uint32_t u) {
        if (u >= triangles || !(planes[u] != vec4(0.0f))) return false;
        const std::uint32_t a = c.triangles[t][k], b = c.triangles[t][(k + 1) % 3];
        for (int j = 0; j < 3; ++j)
            if (neighbours[u][j] == t && c.triangles[u][j] == b && c.triangles[u][(j + 1) % 3] == a) return true;
        return false;
    };
    std::size_t boundary = 0;
    for (std::uint32_t t = 0; t < triangles; ++t) {
        if (planes[t] == vec4(0.0f)) continue;
        for (int k = 0; k < 3; ++k) {
            std::uint32_t& u = neighbours[t][k];
            if (u != content::MeshTopology::kNone && !matches(t, k, u)) u = content::MeshTopology::kNone;
            if (u == content::MeshTopology::kNone) ++boundary;
        }
    }
    c.boundaryEdges = boundary;
    for (const vec4& plane : planes) {
        c.planeX.push_back(plane.x);
        c.planeY.push_back(plane.y);
        c.planeZ.push_back(plane.z);
        c.planeD.push_back(plane.w);
    }
    const auto none = std::uint32_t(triangles);
    for (std::uint32_t t = 0; t < triangles; ++t) {
        if (planes[t] == vec4(0.0f)) continue;
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t u = neighbours[t][k];
            if (u != content::MeshTopology::kNone && u < t) continue;  // listed by the lower triangle
            c.edges.push_back({c.triangles[t][k], c.triangles[t][(k + 1) % 3], t, u == content::MeshTopology::kNone ? none : u});
        }
    }
    c.nonManifoldEdges = topology.nonManifoldEdges;
    // Degenerate triangles (a UV sphere's poles) bound nothing and are skipped; the mesh is closed when every edge
    // of the others is matched, which `boundary` counts (a zero-area sliver between real triangles leaves its
    // neighbours' edges unmatched, so it opens the mesh as it should).
    c.closed = boundary == 0 && topology.refusedTriangles == 0 && triangles > topology.degenerateTriangles;
    if (!c.positions.empty()) {
        vec3 lo = c.positions[0], hi = c.positions[0];
        for (const vec3& p : c.positions) {
            lo = glm::min(lo, p);
            hi = glm::max(hi, p);
        }
        c.center = (lo + hi) * 0.5f;
        float r2 = 0.0f;
        for (const vec3& p : c.positions) r2 = std::max(r2, glm::dot(p - c.center, p - c.center));
        c.radius = std::sqrt(r2);
    }
    return c;
}

vec4 homogeneousLight(const RenderLight& light) {
    if (light.kind == LightKind::Directional) return vec4(-light.direction, 0.0f);
    return vec4(light.position, 1.0f);
}

void placeCaster(const CasterMesh& mesh, const mat4& model, bool mirrored, PlacedCaster& out) {
    out.mesh = &mesh;
    out.inverseModel = glm::inverse(model);
    out.mirrored = mirrored;
    out.renderPositions.resize(mesh.positions.size());
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) out.renderPositions[i] = vec3(model * vec4(mesh.positions[i], 1.0f));
    out.center = vec3(model * vec4(mesh.center, 1.0f));
    const float scale = std::max({glm::length(vec3(model[0])), glm::length(vec3(model[1])), glm::length(vec3(model[2]))});
    out.radius = mesh.radius * scale;
}

float extrusionDistance(const RenderLight& light, const vec3& center, float radius) {
    const float range = light.range;
    if (light.kind == LightKind::Directional || range <= 0.0f) return 0.0f;
    const float d = glm::distance(center, light.position);
    if (d <= radius * 1.001f) return 0.0f;
    const float D = std::max(range * d / std::sqrt(d * d - radius * radius), d + radius) * 1.01f;
    return std::isfinite(D) ? D : 0.0f;
}

namespace {

// Per triangle, which side of it the light is on, in `orientation` (one more entry, 0, stands for the triangle
// across every boundary edge): +1 facing the light, -1 facing away where both sides bound the volume (open
// meshes, or a light inside the caster's bounds), 0 for triangles that bound nothing.
void orientTriangles(const PlacedCaster& caster, const vec4& light, std::vector<std::int8_t>& orientation) {
    const CasterMesh& m = *caster.mesh;
    const std::size_t triangles = m.triangles.size();
    const vec4 objectLight = caster.inverseModel * light;
    const std::vector<vec3>& P = caster.renderPositions;
    const bool point = light.w != 0.0f;
    const vec3 L(light);
    // A closed mesh bounds its volume with the triangles facing away from the light only when the light is
    // provably outside the solid (outside its bounding sphere): the silhouette is the same as the light-facing
    // half's, but the volume starts at the far side, which lets it leave out the terminator triangles (see
    // ShadowVolumes.hpp). A light inside would see only back faces, so then both sides count, as for open meshes
    // (the count is then 1 or 2 wherever the mesh is in the way).
    const vec3 d = L - caster.center;
    const bool lightInBounds = point && glm::dot(d, d) <= caster.radius * caster.radius * 1.0001f + 1e-12f;
    const bool backOnly = m.closed && !lightInBounds;
    orientation.resize(triangles + 1);
    orientation[triangles] = 0;  // the "triangle" across every boundary edge
    // A triangle whose plane passes within a millionth of the caster's extent of the light (a light lying on a
    // surface) is edge-on: its volume is flat, and rasterising a nearly flat volume coplanar with the surface
    // would z-fight. It counts as neither side (o = 0), which keeps the volume closed.
    const float edgeOn = objectLight.w != 0.0f
                             ? 1e-6f * (m.radius + glm::length(vec3(objectLight) / objectLight.w - m.center)) * std::abs(objectLight.w)
                             : 1e-6f * glm::length(vec3(objectLight));
    // Facing, in object space (a plane's side is invariant under the placement): a branch-free loop over the
    // planes' arrays, which the compiler vectorises.
    {
        const float lx = objectLight.x, ly = objectLight.y, lz = objectLight.z, lw = objectLight.w;
        const float* px = m.planeX.data();
        const float* py = m.planeY.data();
        const float* pz = m.planeZ.data();
        const float* pd = m.planeD.data();
        std::int8_t* o = orientation.data();
        if (backOnly && !m.terminatorSine2.empty()) {
            // Terminator triangles: facing away from the light by less than their vertex normals lean from their
            // face normal, so smooth shading still lights part of them. They bound nothing, so the volume's
            // silhouette moves past them and they are not shadowed by their own solid (DOOM 3 likewise skips
            // self-shadowing at the terminator); what is lost is the shadow of that one strip of the solid, a
            // facet wide at its edge. With q = L - c w (c the centroid; the light's direction for w = 0),
            // sd = n.q, so the test cos(n, q) > -sin is sd^2 < sin^2 |q|^2 for a triangle facing away.
            const float* cx = m.centroidX.data();
            const float* cy = m.centroidY.data();
            const float* cz = m.centroidZ.data();
            const float* sine2 = m.terminatorSine2.data();
            for (std::size_t t = 0; t < triangles; ++t) {
                const float sd = px[t] * lx + py[t] * ly + pz[t] * lz + pd[t] * lw;
                const float qx = lx - cx[t] * lw, qy = ly - cy[t] * lw, qz = lz - cz[t] * lw;
                const bool terminator = sd * sd < sine2[t] * (qx * qx + qy * qy + qz * qz);
                o[t] = -std::int8_t((sd < -edgeOn) & !terminator);
            }
        } else {
            const std::int8_t front = backOnly ? 0 : 1;
            for (std::size_t t = 0; t < triangles; ++t) {
                const float sd = px[t] * lx + py[t] * ly + pz[t] * lz + pd[t] * lw;
                o[t] = std::int8_t(std::int8_t(sd > edgeOn) * front - std::int8_t(sd < -edgeOn));
            }
        }
    }
    if (lightInBounds) {
        // A vertex exactly at the light has no direction to extrude along: its triangles bound no volume
        // (they contain the light, so they shadow nothing), and dropping whole triangles keeps the volume closed.
        for (std::size_t t = 0; t < triangles; ++t)
            for (int k = 0; k < 3 && orientation[t]; ++k) {
                const vec3 e = P[m.triangles[t][k]] - L;
                if (!(glm::dot(e, e) > 1e-12f)) orientation[t] = 0;
            }
    }
}

}  // namespace

VolumeCounts appendShadowVolume(const PlacedCaster& caster, const vec4& light, std::vector<vec4>& sides,
                                std::vector<vec4>* caps, std::vector<std::int8_t>& orientation, float extrusion) {
    orientTriangles(caster, light, orientation);
    const CasterMesh& m = *caster.mesh;
    const std::size_t triangles = m.triangles.size();
    const std::vector<vec3>& P = caster.renderPositions;
    const bool point = light.w != 0.0f;
    const vec3 L(light);
    const bool finite = point && extrusion > 0.0f;
    auto extruded = [&](std::uint32_t i) {
        if (finite) return vec4(L + glm::normalize(P[i] - L) * extrusion, 1.0f);
        return point ? vec4(P[i] - L, 0.0f) : vec4(-L, 0.0f);
    };
    auto emitTo = [&](std::vector<vec4>& out, const vec4& a, const vec4& b, const vec4& c) {
        out.push_back(a);
        if (caster.mirrored) {
            out.push_back(c);
            out.push_back(b);
        } else {
            out.push_back(b);
            out.push_back(c);
        }
    };
    auto emit = [&](const vec4& a, const vec4& b, const vec4& c) { emitTo(sides, a, b, c); };
    VolumeCounts counts;
    // Side quads: per edge, |o_t - o_u| quads along the direction of the light-facing orientation.
    const std::int8_t* o = orientation.data();
    for (const CasterMesh::Edge& e : m.edges) {
        const int net = o[e.front] - o[e.back];
        if (net == 0) continue;
        std::uint32_t a = e.a, b = e.b;
        if (net < 0) std::swap(a, b);
        const vec4 A(P[a], 1.0f), B(P[b], 1.0f);
        for (int rep = std::abs(net); rep > 0; --rep) {
            if (point) {
                const vec4 EA = extruded(a), EB = extruded(b);
                emit(A, EA, EB);
                emit(A, EB, B);
                counts.sideTriangles += 2;
            } else {
                emit(A, extruded(a), B);  // every vertex extrudes to the same point at infinity
                counts.sideTriangles += 1;
            }
        }
    }
    // Caps. Z-fail needs both. Z-pass needs none while the volume is closed at infinity; a truncated volume ends
    // at a finite dark cap, which a view ray can enter through, so z-pass draws that one (never the light cap,
    // which lies on the caster's own surface) with the sides.
    if (caps || finite) {
        for (std::uint32_t t = 0; t < triangles; ++t) {
            if (!orientation[t]) continue;
            std::uint32_t a = m.triangles[t][0], b = m.triangles[t][1], c = m.triangles[t][2];
            if (orientation[t] < 0) std::swap(b, c);
            if (caps) {
                emitTo(*caps, vec4(P[a], 1.0f), vec4(P[b], 1.0f), vec4(P[c], 1.0f));  // light cap: the triangle, facing the light
                ++counts.capTriangles;
            }
            if (point) {
                // Dark cap: at infinity or the truncation distance, facing away from the light.
                emitTo(caps ? *caps : sides, extruded(c), extruded(b), extruded(a));
                ++counts.capTriangles;
            }
        }
    }
    return counts;
}

}  // namespace facet::render::shadows
