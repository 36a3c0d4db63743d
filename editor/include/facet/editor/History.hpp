#pragma once
// Undo and redo for every edit the editor makes. An edit is recorded as the states of the entities it touched,
// before and after: each entity's copyable components (copied through the type-erased ComponentType
// operations, so a game's own components are covered with no editor code) and its parent. Undo writes the
// before states back, redo the after states; an entity that did not exist on one side is destroyed or created.
// One mechanism serves inspector fields, gizmo drags, reparenting, create, delete, duplicate, import and Play.
//
// Entity ids: re-creating an entity (undoing a delete) gives it a new id. The history keeps an alias from the
// id an edit recorded to the live one, so older edits still find their entities.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include <facet/ecs/Registry.hpp>

namespace facet::editor {

// One component's value, copied out of the registry (immutable; shared between the edits that hold it).
struct ComponentValue {
    ecs::ComponentId id = 0;
    std::shared_ptr<void> value;
};

struct EntityState {
    std::vector<ComponentValue> components;  // every copyable component but Hierarchy and WorldTransform
    ecs::Entity parent;                      // as recorded (resolved through the aliases when applied)
};

// `root` and its descendants, parents first and siblings in their order (what re-linking in reverse restores).
std::vector<ecs::Entity> subtreeInOrder(const ecs::Registry& registry, ecs::Entity root);
// The world matrix e's transform is relative to: its nearest ancestor's that has one (propagation passes
// Transform-less nodes through), else identity.
glm::mat4 parentWorldOf(const ecs::Registry& registry, ecs::Entity e);

// The state of `e` now (e must be valid).
EntityState captureEntity(const ecs::Registry& registry, ecs::Entity e);
// A copy of one component's value of `e`, or an empty value when it has none.
ComponentValue captureComponent(const ecs::Registry& registry, ecs::Entity e, ecs::ComponentId id);

struct EntityChange {
    ecs::Entity entity;  // as recorded
    std::optional<EntityState> before, after;  // nullopt: the entity does not exist on that side
};

struct Edit {
    std::string label;
    std::vector<EntityChange> changes;  // parents before children
    std::uint64_t serial = 0;          // assigned by the history
};

class History {
public:
    explicit History(ecs::Registry& registry) : registry_(&registry) {}

    // Records an edit already made to the registry. With a merge key equal to the last edit's, while merging is
    // open (closeMerge not called since), the two become one step: the first's before, this one's after (a drag,
    // or typing into a field, is one step).
    void push(Edit edit, const std::string& mergeKey = {});
    // Ends the current merge (the editor calls it when no widget or gizmo is being dragged).
    void closeMerge() { mergeKey_.clear(); }

    bool canUndo() const { return cursor_ > 0; }
    bool canRedo() const { return cursor_ < edits_.size(); }
    void undo();
    void redo();
    // Undoes or redoes until `count` edits are applied (the history list's click).
    void jumpTo(std::size_t count);

    const std::vector<Edit>& edits() const { return edits_; }
    std::size_t applied() const { return cursor_; }  // edits_[0, applied) are in effect

    // Unsaved changes: the applied edits differ from those at the last markSaved (or clear).
    bool dirty() const { return currentSerial() != savedSerial_; }
    void markSaved() { savedSerial_ = currentSerial(); }
    void clear();  // a new scene: no history, nothing unsaved

    // The live entity for an id an edit recorded (kNullEntity when it does not exist now), and the id edits
    // record for a live entity (its first id, when it was re-created). Selections hold recorded ids too.
    ecs::Entity resolve(ecs::Entity recorded) const;
    ecs::Entity recordedId(ecs::Entity live) const;
    // captureEntity with the parent as a recorded id: the state an edit stores.
    EntityState capture(ecs::Entity live) const;
    // Writes states into the registry: each change's after (or before) state.
    void apply(const std::vector<EntityChange>& changes, bool after);

private:
    std::uint64_t currentSerial() const { return cursor_ == 0 ? 0 : edits_[cursor_ - 1].serial; }
    ecs::Registry* registry_;
    std::vector<Edit> edits_;
    std::size_t cursor_ = 0;
    std::uint64_t nextSerial_ = 1, savedSerial_ = 0;
    std::string mergeKey_;
    std::unordered_map<std::uint64_t, ecs::Entity> alias_;     // recorded packed id -> live entity
    std::unordered_map<std::uint64_t, ecs::Entity> recorded_;  // live packed id -> recorded id (aliased ones)
};

// Collects the entities one edit touches: touch() before changing an entity (its before state), created()
// after creating one; commit() captures every after state and pushes the edit. Entities destroyed by the edit
// get no after state.
class EditRecorder {
public:
    EditRecorder(History& history, ecs::Registry& registry, std::string label, std::string mergeKey = {})
        : history_(history), registry_(registry), label_(std::move(label)), mergeKey_(std::move(mergeKey)) {}
    void touch(ecs::Entity e);
    void touchSubtree(ecs::Entity root);  // e and every descendant, parents first
    void created(ecs::Entity e);
    bool empty() const { return changes_.empty(); }
    void commit();
    // With the label and merge key known only once the edit is made (the inspector's).
    void commit(std::string label, std::string mergeKey) {
        label_ = std::move(label);
        mergeKey_ = std::move(mergeKey);
        commit();
    }

private:
    History& history_;
    ecs::Registry& registry_;
    std::string label_, mergeKey_;
    std::vector<EntityChange> changes_;
};

}  // namespace facet::editor
