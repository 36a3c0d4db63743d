#include <algorithm>
#include <cstdint>
#include <cstdlib>

#include <facet/ecs/Archetype.hpp>
#include <facet/ecs/GrowableBlock.hpp>

namespace facet::ecs::detail {


// Memory: trivially copyable values with ordinary alignment (and the tick array) grow as GrowableBlocks, which
// for large blocks remap pages instead of copying them and populate the new ones in one call. Other types get a
// fresh aligned block and are relocated one by one.
namespace {
bool reallocatable(const ComponentType& t) { return t.trivial && t.align <= alignof(std::max_align_t); }
std::align_val_t alignmentOf(const ComponentType& t) {
    return static_cast<std::align_val_t>(std::max<std::size_t>(t.align, alignof(std::max_align_t)));
}
}  // namespace

ComponentColumn::ComponentColumn(ComponentColumn&& o) noexcept
    : changed(o.changed), type_(o.type_), stride_(o.stride_), trivial_(o.trivial_), data_(o.data_), capacity_(o.capacity_) {
    o.data_ = nullptr;
    o.changed = nullptr;
    o.capacity_ = 0;
}

ComponentColumn::~ComponentColumn() {
    // Values are destroyed by the owner (it knows how many are alive); only the memory is released here.
    if (reallocatable(*type_))
        freeBlock(data_, capacity_ * std::max<std::size_t>(stride_, 1));
    else
        ::operator delete(data_, alignmentOf(*type_));
    freeBlock(changed, capacity_ * sizeof(std::uint32_t));
}

void ComponentColumn::reserve(std::size_t n, std::size_t size) {
    if (n <= capacity_) return;
    const std::size_t newCapacity = std::max({n, capacity_ * 2, std::size_t(16)});
    const std::size_t bytes = newCapacity * std::max<std::size_t>(stride_, 1);
    if (reallocatable(*type_)) {
        data_ = static_cast<std::byte*>(growBlock(data_, capacity_ * std::max<std::size_t>(stride_, 1), bytes));
    } else {
        auto* fresh = static_cast<std::byte*>(::operator new(bytes, alignmentOf(*type_)));
        for (std::size_t i = 0; i < size; ++i) type_->relocate(fresh + i * stride_, data_ + i * stride_);
        ::operator delete(data_, alignmentOf(*type_));
        data_ = fresh;
    }
    changed = static_cast<std::uint32_t*>(growBlock(changed, capacity_ * sizeof(std::uint32_t), newCapacity * sizeof(std::uint32_t)));
    capacity_ = newCapacity;
}


void* SparseSet::insert(Entity e, std::uint32_t tick) {
    const std::uint32_t p = e.index >> kPageBits;
    if (p >= pages_.size()) pages_.resize(p + 1);
    if (!pages_[p]) pages_[p] = std::make_unique<std::uint32_t[]>(std::size_t(1) << kPageBits);  // zeroed
    const std::size_t pos = dense_.size();
    values_.reserve(pos + 1, pos);
    dense_.push_back(e);
    pages_[p][e.index & kPageMask] = static_cast<std::uint32_t>(pos + 1);
    values_.changed[pos] = tick;
    return values_.at(pos);
}

bool SparseSet::erase(Entity e) {
    if (!contains(e)) return false;
    const std::uint32_t pos = position(e);
    const std::uint32_t last = static_cast<std::uint32_t>(dense_.size() - 1);
    values_.destroyAt(pos);
    if (pos != last) {
        values_.relocateTo(last, values_, pos);
        dense_[pos] = dense_[last];
        pages_[dense_[pos].index >> kPageBits][dense_[pos].index & kPageMask] = pos + 1;
    }
    dense_.pop_back();
    pages_[e.index >> kPageBits][e.index & kPageMask] = 0;
    return true;
}

void SparseSet::forgetRelocated() {
    for (Entity e : dense_) pages_[e.index >> kPageBits][e.index & kPageMask] = 0;
    dense_.clear();
}

}  // namespace facet::ecs::detail
