#pragma once
// GlName: a move-only owner of one GL object name, deleted through `Deleter` in the destructor.
// Every GL object in Facet is owned by one of these (wrapped by Buffer, Texture, ...), so nothing leaks and
// nothing is deleted twice. A zero name is the "failed/empty" state; operations on it are skipped.
#include <cstdint>
#include <utility>

namespace facet::render::gl {

namespace detail {
// Counts the GL names GlName owns (liveObjectCount in Gl.hpp): soak tests check that it stays flat.
void countLiveObjects(int delta);
}  // namespace detail

template <void (*Deleter)(std::uint32_t)>
class GlName {
public:
    GlName() = default;
    explicit GlName(std::uint32_t name) : name_(name) {
        if (name_) detail::countLiveObjects(1);
    }
    GlName(GlName&& o) noexcept : name_(std::exchange(o.name_, 0)) {}
    GlName& operator=(GlName&& o) noexcept {
        if (this != &o) {
            reset();
            name_ = std::exchange(o.name_, 0);
        }
        return *this;
    }
    GlName(const GlName&) = delete;
    GlName& operator=(const GlName&) = delete;
    ~GlName() { reset(); }

    std::uint32_t get() const { return name_; }
    explicit operator bool() const { return name_ != 0; }
    void reset() {
        if (name_) {
            Deleter(name_);
            detail::countLiveObjects(-1);
        }
        name_ = 0;
    }

private:
    std::uint32_t name_ = 0;
};

}  // namespace facet::render::gl
