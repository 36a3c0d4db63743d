#pragma once
// Component type identity and the type-erased operations storage needs (relocate, copy, destroy, construct).
// Each C++ type gets a process-wide ComponentId on first use. Storage:
// Table keeps it in archetype tables: fastest iteration, add/remove moves the entity's row.
// Sparse keeps it in a sparse set beside the tables: add/remove is O(1) and does not move the entity, at the cost
// of an indirection when iterated together with table components.
// A type that declares nothing is automatic: it starts in the tables, and each registry moves it into a sparse
// set while it is removed far more often than it is iterated, and back when iteration dominates (Registry.hpp,
// docs/ecs.md). A type pins its storage with a static member
//   static constexpr facet::ecs::Storage kStorage = facet::ecs::Storage::Sparse;  // or Storage::Table
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <new>
#include <string_view>
#include <type_traits>
#include <typeinfo>
#include <utility>

namespace facet::ecs {

using ComponentId = std::uint32_t;
inline constexpr ComponentId kMaxComponentTypes = 256;  // ComponentMask width

enum class Storage : std::uint8_t { Table, Sparse };

struct ComponentType {
    ComponentId id = 0;
    std::string_view typeName;  // mangled C++ name (reflection gives the readable name)
    std::size_t size = 0;
    std::size_t align = 1;
    Storage storage = Storage::Table;  // the declared storage (Table for automatic types)
    bool automatic = false;            // no kStorage declared: a registry may hold it sparse (see above)
    bool trivial = false;  // trivially copyable: relocation and copies are memcpy
    void (*relocate)(void* dst, void* src) = nullptr;  // move-construct dst from src, then destroy src
    void (*copy)(void* dst, const void* src) = nullptr;  // copy-construct dst from src
    void (*destroy)(void* p) = nullptr;
    void (*construct)(void* p) = nullptr;  // value-initialise
};

namespace detail {
ComponentId registerComponentType(ComponentType type);  // thread-safe; assigns the id
// The type table: written once per type under a lock at registration, read lock-free (an id is only known after
// its registration returned). Inline so hot paths avoid a call.
extern ComponentType gComponentTypes[kMaxComponentTypes];

template <class T>
constexpr Storage storageOf() {
    if constexpr (requires { T::kStorage; })
        return T::kStorage;
    else
        return Storage::Table;
}

template <class T>
ComponentType makeComponentType() {
    ComponentType t;
    t.typeName = typeid(T).name();
    t.size = sizeof(T);
    t.align = alignof(T);
    t.storage = storageOf<T>();
    t.automatic = !requires { T::kStorage; };
    t.trivial = std::is_trivially_copyable_v<T>;
    t.relocate = [](void* dst, void* src) {
        T* s = static_cast<T*>(src);
        ::new (dst) T(std::move(*s));
        s->~T();
    };
    if constexpr (std::is_copy_constructible_v<T>) t.copy = [](void* dst, const void* src) { ::new (dst) T(*static_cast<const T*>(src)); };
    t.destroy = [](void* p) { static_cast<T*>(p)->~T(); };
    if constexpr (std::is_default_constructible_v<T>) t.construct = [](void* p) { ::new (p) T(); };
    return t;
}
}  // namespace detail

// The id of T (registered on first call, then a load of a function-local static).
// const / reference variants forward to the plain type, so `const T&` and `T` share one id.
template <class T>
ComponentId componentId() {
    if constexpr (!std::is_same_v<T, std::remove_cvref_t<T>>) {
        return componentId<std::remove_cvref_t<T>>();
    } else {
        static const ComponentId id = detail::registerComponentType(detail::makeComponentType<T>());
        return id;
    }
}

inline const ComponentType& componentType(ComponentId id) { return detail::gComponentTypes[id]; }

namespace detail {
std::uint32_t nextComponentListId();
// A process-wide id per distinct list of component types, as componentId is per type (create's cached plans).
template <class... Ts>
std::uint32_t componentListId() {
    static const std::uint32_t id = nextComponentListId();
    return id;
}
}  // namespace detail

}  // namespace facet::ecs
