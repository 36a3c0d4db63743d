#pragma once
// Input for Dear ImGui when the editor runs headless (no window, so no GLFW back end): a test queues mouse,
// key and text events and each frame hands the queued ones to ImGui's IO. Dear ImGui 1.86 reads the mouse and
// keys as state sampled once per frame, so a press and its release must arrive in different frames, and so must
// the steps of a drag: each call of apply() takes events up to and including the next change of the mouse
// position, a button or a key, and the driver steps frames until the queue is empty. Keys are GLFW key codes, the indices ImGui's GLFW back end uses, so the editor's shortcuts
// read the same keys in a window and headless.
#include <deque>
#include <string>

#include <glm/glm.hpp>

struct ImGuiIO;

namespace facet::editor {

class UiInput {
public:
    void moveMouse(glm::vec2 pixels);
    void mouseButton(int button, bool down);  // 0 left, 1 right, 2 middle
    void wheel(float steps);
    void key(int glfwKey, bool down);
    void text(const std::string& utf8);
    bool pending() const { return !events_.empty(); }

    // Sets up the key map (once) and moves this frame's events into io.
    void apply(ImGuiIO& io);

private:
    struct Event {
        enum Kind { Move, Button, Wheel, Key, Char } kind;
        glm::vec2 position{0.0f};
        int code = 0;
        bool down = false;
        float amount = 0.0f;
        std::string text = {};  // Char
    };
    std::deque<Event> events_;
    glm::vec2 mouse_{-1.0f};
    bool buttons_[5] = {};
    bool keys_[512] = {};
    bool keyMapSet_ = false;
};

}  // namespace facet::editor
