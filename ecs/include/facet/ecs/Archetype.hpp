#pragma once
// Storage internals (used by Registry's templates; not meant to be touched directly).
//
// Archetype: one table per distinct set of Table-storage components. Each component is a column of contiguous
// values; row r of every column, and entities[r], belong to the same entity. Iterating a query walks matching
// tables column by column, which is as fast as a plain array loop. Adding or removing a Table component moves
// the entity's row to the neighbouring archetype; the neighbour is cached per archetype and component id
// ("edges"), so the move costs a few relocations and no lookup. Removal from a table swaps the last row into
// the hole (rows are unordered).
//
// SparseSet: one per Sparse-storage component type: `dense` entities and values packed contiguously, a paged
// sparse array maps entity index -> dense position + 1 (0 = absent).
//
// Both keep one change tick per value: the tick at which it was last added or changed.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <memory>
#include <utility>
#include <vector>

#include <facet/ecs/ComponentMask.hpp>
#include <facet/ecs/ComponentType.hpp>
#include <facet/ecs/Entity.hpp>
#include <facet/ecs/PodVector.hpp>

namespace facet::ecs::detail {

inline constexpr std::uint32_t kNone = 0xffffffffu;

// A growable, type-erased array of one component type.
class ComponentColumn {
public:
    explicit ComponentColumn(const ComponentType* type)
        : type_(type), stride_(type->size), trivial_(type->trivial) {}
    ComponentColumn(ComponentColumn&& o) noexcept;
    ComponentColumn& operator=(ComponentColumn&&) = delete;
    ComponentColumn(const ComponentColumn&) = delete;
    ~ComponentColumn();

    void* at(std::size_t i) { return data_ + i * stride_; }
    const void* at(std::size_t i) const { return data_ + i * stride_; }
    std::byte* data() { return data_; }
    const ComponentType& type() const { return *type_; }
    // Grows storage to hold at least `n` values, relocating existing ones (`size` of them are alive).
    void reserve(std::size_t n, std::size_t size);
    std::size_t capacity() const { return capacity_; }
    // Relocates value `from` into the uninitialised slot `to`. Trivially copyable values are copied inline for
    // the common small sizes (a memcpy call with a run-time size costs more than the copy itself).
    void relocateTo(std::size_t from, ComponentColumn& dst, std::size_t to) {
        void* d = dst.at(to);
        const void* s = at(from);
        if (trivial_) {
            switch (stride_) {
                case 4: std::memcpy(d, s, 4); break;
                case 8: std::memcpy(d, s, 8); break;
                case 12: std::memcpy(d, s, 12); break;
                case 16: std::memcpy(d, s, 16); break;
                case 0: break;
                default: std::memcpy(d, s, stride_); break;
            }
        } else {
            type_->relocate(d, const_cast<void*>(s));
        }
        dst.changed[to] = changed[from];
    }
    // Relocates values [from, from + count) into the uninitialised slots [to, to + count) of `dst` (another
    // column): one block copy for trivially copyable values and their ticks.
    void relocateRange(std::size_t from, std::size_t count, ComponentColumn& dst, std::size_t to) {
        if (count == 0) return;
        if (trivial_) {
            if (stride_) std::memcpy(dst.at(to), at(from), count * stride_);
        } else {
            for (std::size_t i = 0; i < count; ++i) type_->relocate(dst.at(to + i), at(from + i));
        }
        std::memcpy(dst.changed + to, changed + from, count * sizeof(std::uint32_t));
    }
    void destroyAt(std::size_t i) {
        if (!trivial_) type_->destroy(at(i));
    }

    std::uint32_t* changed = nullptr;  // per value: tick of the last add, emplace, patch or markChanged

private:
    const ComponentType* type_;
    std::size_t stride_;  // cached from type_: hot paths avoid the extra dependent load
    bool trivial_;
    std::byte* data_ = nullptr;
    std::size_t capacity_ = 0;
};

struct Archetype;

// A row move along one edge between two archetypes, worked out once: which source column goes to which
// destination column, and which source columns are destroyed (the removed component's). Cached per archetype
// and component id and holding the columns themselves (an archetype's columns never move once it exists), so a
// move reads no lookup table and no archetype list.
struct TransferPlan {
    Archetype* src = nullptr;
    Archetype* dst = nullptr;
    std::vector<std::pair<ComponentColumn*, ComponentColumn*>> moves;  // (source column, destination column)
    std::vector<ComponentColumn*> drops;                              // source columns the destination lacks
    ComponentColumn* added = nullptr;                                 // destination column of the added component
};

struct Archetype {
    std::uint32_t index = 0;
    ComponentMask mask;
    std::vector<ComponentId> ids;          // sorted
    std::vector<ComponentColumn> columns;  // parallel to ids
    std::vector<std::int16_t> columnOf;    // component id -> column index, -1 when absent (kMaxComponentTypes)
    PodVector<Entity> entities;            // row -> entity
    std::vector<std::uint32_t> addEdge;    // component id -> archetype with it added (kNone: not computed yet)
    std::vector<std::uint32_t> removeEdge;
    std::vector<TransferPlan*> addPlan;     // component id -> its plan in plans (null: not made yet)
    std::vector<TransferPlan*> removePlan;
    std::vector<std::unique_ptr<TransferPlan>> plans;

    std::size_t size() const { return entities.size(); }
    ComponentColumn* column(ComponentId id) {
        const int c = columnOf[id];
        return c >= 0 ? &columns[std::size_t(c)] : nullptr;
    }
    // Makes room in every column for `n` more rows (their slots uninitialised until written; the entity list
    // grows as they are appended).
    void reserveRows(std::size_t n) {
        const std::size_t rows = entities.size();
        if (rows + n > rowCapacity && !columns.empty()) growColumns(rows + n);
    }
    // Appends a row for `e` with every column slot uninitialised; returns the row.
    std::uint32_t pushRow(Entity e) {
        const std::size_t row = entities.size();
        if (row >= rowCapacity && !columns.empty()) growColumns(row + 1);
        entities.push_back(e);
        return static_cast<std::uint32_t>(row);
    }
    void growColumns(std::size_t rows) {
        for (auto& c : columns) c.reserve(rows, entities.size());
        rowCapacity = columns.front().capacity();  // every column grows by the same rule
    }
    std::size_t rowCapacity = 0;  // the columns' common capacity, kept here so a push reads no column
};

class SparseSet {
public:
    explicit SparseSet(const ComponentType* type) : values_(type) {}
    bool contains(Entity e) const {
        const std::uint32_t p = e.index >> kPageBits;
        if (p >= pages_.size() || !pages_[p]) return false;
        const std::uint32_t slot = pages_[p][e.index & kPageMask];
        return slot != 0 && dense_[slot - 1] == e;
    }
    std::uint32_t position(Entity e) const { return pages_[e.index >> kPageBits][e.index & kPageMask] - 1; }
    void* get(Entity e) { return contains(e) ? values_.at(position(e)) : nullptr; }
    // Adds an uninitialised slot for e (which must be absent) and returns it.
    void* insert(Entity e, std::uint32_t tick);
    // Destroys e's value (if present), moving the last value into its slot.
    bool erase(Entity e);
    // Empties the set whose values were all relocated elsewhere already (none is destroyed).
    void forgetRelocated();
    std::size_t size() const { return dense_.size(); }
    const std::vector<Entity>& entities() const { return dense_; }
    ComponentColumn& values() { return values_; }

private:
    static constexpr std::uint32_t kPageBits = 12, kPageMask = (1u << kPageBits) - 1;
    std::vector<std::unique_ptr<std::uint32_t[]>> pages_;
    std::vector<Entity> dense_;
    ComponentColumn values_;
};

}  // namespace facet::ecs::detail
