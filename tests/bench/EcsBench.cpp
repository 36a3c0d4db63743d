// ECS benchmarks (issue 3's table): ns per entity for N = 10k and 1M, single thread, -O2.
//   a. create N entities with Position and Velocity      b. iterate (Position, Velocity): pos += vel * dt
//   c. iterate (Position, Velocity, Mass), half have Mass (per matched entity)
//   d. add then remove Mass on every entity (one at a time; and as bulk toggles, emplaceAll / removeAll)
//   e. destroy all entities
//   floor: the same loop as (b) over a plain array of structs.
// Plus transform propagation over a 100k-entity hierarchy when 1% of it moved, against a full update.
// Run: build/release/tests/facet_ecs_bench --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <algorithm>
#include <random>
#include <vector>

#include <facet/ecs/Hierarchy.hpp>
#include <facet/ecs/Registry.hpp>

using namespace facet;
using ecs::Entity;

namespace {

struct Position {
    float x = 0, y = 0, z = 0;
};
struct Velocity {
    float x = 0, y = 0, z = 0;
};
struct Mass {
    float value = 1;
};
// The same data as a Sparse-storage component: the per-type choice for components that are toggled often.
struct SparseMass {
    static constexpr ecs::Storage kStorage = ecs::Storage::Sparse;
    float value = 1;
};

constexpr float kDt = 1.0f / 60.0f;

void perEntity(benchmark::State& state, std::int64_t entities) {
    state.counters["ns/entity"] =
        benchmark::Counter(double(entities), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void fill(ecs::Registry& r, std::int64_t n, bool halfMass) {
    for (std::int64_t i = 0; i < n; ++i) {
        const Entity e = r.create(Position{float(i), 0, 0}, Velocity{1, 2, 3});
        if (halfMass && (i & 1)) r.emplace<Mass>(e, Mass{2});
    }
}

void BM_Floor_ArrayOfStructs(benchmark::State& state) {
    struct Both {
        Position p;
        Velocity v;
    };
    std::vector<Both> data(std::size_t(state.range(0)), Both{{0, 0, 0}, {1, 2, 3}});
    for (auto _ : state) {
        for (Both& b : data) {
            b.p.x += b.v.x * kDt;
            b.p.y += b.v.y * kDt;
            b.p.z += b.v.z * kDt;
        }
        benchmark::DoNotOptimize(data.data());
        benchmark::ClobberMemory();
    }
    perEntity(state, state.range(0));
}

void BM_A_Create(benchmark::State& state) {
    for (auto _ : state) {
        state.PauseTiming();
        {
            ecs::Registry r;
            state.ResumeTiming();
            for (std::int64_t i = 0; i < state.range(0); ++i) benchmark::DoNotOptimize(r.create(Position{}, Velocity{}));
            state.PauseTiming();
        }
        state.ResumeTiming();
    }
    perEntity(state, state.range(0));
}

void BM_B_Iterate(benchmark::State& state) {
    ecs::Registry r;
    fill(r, state.range(0), false);
    auto q = r.query<Position, const Velocity>();
    for (auto _ : state) {
        q.each([](Entity, Position& p, const Velocity& v) {
            p.x += v.x * kDt;
            p.y += v.y * kDt;
            p.z += v.z * kDt;
        });
        benchmark::ClobberMemory();
    }
    perEntity(state, state.range(0));
}

template <class MassType>
void iterateHalfWithMass(benchmark::State& state) {
    ecs::Registry r;
    for (std::int64_t i = 0; i < state.range(0); ++i) {
        const Entity e = r.create(Position{float(i), 0, 0}, Velocity{1, 2, 3});
        if (i & 1) r.emplace<MassType>(e, MassType{2});
    }
    auto q = r.query<Position, const Velocity, const MassType>();
    for (auto _ : state) {
        q.each([](Entity, Position& p, const Velocity& v, const MassType& m) {
            const float k = kDt * m.value;
            p.x += v.x * k;
            p.y += v.y * k;
            p.z += v.z * k;
        });
        benchmark::ClobberMemory();
    }
    perEntity(state, state.range(0) / 2);
}
void BM_C_IterateHalfWithMass(benchmark::State& state) { iterateHalfWithMass<Mass>(state); }
void BM_C_Sparse_IterateHalfWithMass(benchmark::State& state) { iterateHalfWithMass<SparseMass>(state); }

template <class MassType>
void addRemoveMass(benchmark::State& state) {
    ecs::Registry r;
    std::vector<Entity> entities;
    for (std::int64_t i = 0; i < state.range(0); ++i) entities.push_back(r.create(Position{}, Velocity{}));
    for (auto _ : state) {
        for (Entity e : entities) r.emplace<MassType>(e, MassType{3});
        for (Entity e : entities) r.remove<MassType>(e);
    }
    perEntity(state, state.range(0));
}
void BM_D_AddRemoveMass(benchmark::State& state) { addRemoveMass<Mass>(state); }

// (d) as bulk toggles: emplaceAll / removeAll over every entity (the whole table moves as block copies), and
// over every other entity (a partial batch, moved row by row).
void addRemoveBatch(benchmark::State& state, std::size_t stride) {
    ecs::Registry r;
    std::vector<Entity> entities;
    for (std::int64_t i = 0; i < state.range(0); ++i) {
        const Entity e = r.create(Position{}, Velocity{});
        if (std::size_t(i) % stride == 0) entities.push_back(e);
    }
    for (auto _ : state) {
        r.emplaceAll<Mass>(entities, Mass{3});
        r.removeAll<Mass>(entities);
    }
    perEntity(state, std::int64_t(entities.size()));
}
void BM_D_Batch_AddRemoveMass(benchmark::State& state) { addRemoveBatch(state, 1); }
void BM_D_BatchHalf_AddRemoveMass(benchmark::State& state) { addRemoveBatch(state, 2); }
void BM_D_Sparse_AddRemoveMass(benchmark::State& state) { addRemoveMass<SparseMass>(state); }

void BM_E_Destroy(benchmark::State& state) {
    std::vector<Entity> entities;
    for (auto _ : state) {
        state.PauseTiming();
        {
            ecs::Registry r;
            entities.clear();
            for (std::int64_t i = 0; i < state.range(0); ++i) entities.push_back(r.create(Position{}, Velocity{}));
            state.ResumeTiming();
            for (Entity e : entities) r.destroy(e);
            state.PauseTiming();
        }
        state.ResumeTiming();
    }
    perEntity(state, state.range(0));
}

// A 100k-entity forest: 1000 roots, each with a 99-node subtree (depth up to ~6).
struct Forest {
    ecs::Registry r;
    std::vector<Entity> nodes;
    Forest() {
        std::mt19937 rng(7);
        for (int root = 0; root < 1000; ++root) {
            const std::size_t first = nodes.size();
            nodes.push_back(r.create(ecs::Transform{vec3(float(root), 0, 0)}));
            for (int i = 1; i < 100; ++i) {
                const Entity e = r.create(ecs::Transform{vec3(0.1f, 0.2f, 0.3f)});
                ecs::setParent(r, e, nodes[first + rng() % std::size_t(i)]);
                nodes.push_back(e);
            }
        }
        ecs::updateWorldTransforms(r);
    }
};

void BM_Propagate_Full(benchmark::State& state) {
    Forest f;
    for (auto _ : state) benchmark::DoNotOptimize(ecs::updateAllWorldTransforms(f.r));
    perEntity(state, std::int64_t(f.nodes.size()));
}

// 1% of the entities, chosen among leaves, so exactly 1% of world matrices need recomputing: the cost should be
// ~1% of a full update plus the fixed per-update overhead.
void BM_Propagate_OnePercentLeavesMoved(benchmark::State& state) {
    Forest f;
    std::vector<Entity> leaves;
    for (Entity e : f.nodes)
        if (ecs::childrenOf(f.r, e).empty()) leaves.push_back(e);
    std::mt19937 rng(13);
    std::shuffle(leaves.begin(), leaves.end(), rng);
    leaves.resize(f.nodes.size() / 100);
    for (auto _ : state) {
        for (Entity e : leaves) f.r.patch<ecs::Transform>(e, [](ecs::Transform& t) { t.translation.x += 0.01f; });
        benchmark::DoNotOptimize(ecs::updateWorldTransforms(f.r));
    }
    perEntity(state, std::int64_t(f.nodes.size()));
}

// 1% of the entities chosen anywhere: their descendants move too (about 4.6% of the forest).
void BM_Propagate_OnePercentMoved(benchmark::State& state) {
    Forest f;
    std::mt19937 rng(11);
    std::vector<Entity> moved;
    for (std::size_t i = 0; i < f.nodes.size() / 100; ++i) moved.push_back(f.nodes[rng() % f.nodes.size()]);
    for (auto _ : state) {
        for (Entity e : moved) f.r.patch<ecs::Transform>(e, [](ecs::Transform& t) { t.translation.x += 0.01f; });
        benchmark::DoNotOptimize(ecs::updateWorldTransforms(f.r));
    }
    perEntity(state, std::int64_t(f.nodes.size()));
}

}  // namespace

BENCHMARK(BM_Floor_ArrayOfStructs)->Arg(10'000)->Arg(1'000'000);
BENCHMARK(BM_A_Create)->Arg(10'000)->Arg(1'000'000);
BENCHMARK(BM_B_Iterate)->Arg(10'000)->Arg(1'000'000);
BENCHMARK(BM_C_IterateHalfWithMass)->Arg(10'000)->Arg(1'000'000);
BENCHMARK(BM_D_AddRemoveMass)->Arg(10'000)->Arg(1'000'000);
BENCHMARK(BM_D_Batch_AddRemoveMass)->Arg(10'000)->Arg(1'000'000);
BENCHMARK(BM_D_BatchHalf_AddRemoveMass)->Arg(10'000)->Arg(1'000'000);
BENCHMARK(BM_E_Destroy)->Arg(10'000)->Arg(1'000'000);
BENCHMARK(BM_C_Sparse_IterateHalfWithMass)->Arg(10'000)->Arg(1'000'000);
BENCHMARK(BM_D_Sparse_AddRemoveMass)->Arg(10'000)->Arg(1'000'000);
BENCHMARK(BM_Propagate_Full);
BENCHMARK(BM_Propagate_OnePercentMoved);
BENCHMARK(BM_Propagate_OnePercentLeavesMoved);
