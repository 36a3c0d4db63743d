#include <GLFW/glfw3.h>
#include <imgui.h>

#include <facet/editor/UiInput.hpp>

namespace facet::editor {

void UiInput::moveMouse(glm::vec2 pixels) { events_.push_back(Event{Event::Move, pixels}); }

void UiInput::mouseButton(int button, bool down) {
    if (button >= 0 && button < 5) events_.push_back(Event{Event::Button, {}, button, down});
}

void UiInput::wheel(float steps) { events_.push_back(Event{Event::Wheel, {}, 0, false, steps}); }

void UiInput::key(int glfwKey, bool down) {
    if (glfwKey >= 0 && glfwKey < 512) events_.push_back(Event{Event::Key, {}, glfwKey, down});
}

void UiInput::text(const std::string& utf8) {
    // Decoded by ImGui (AddInputCharactersUTF8) when applied: one event for the whole string.
    Event e{Event::Char};
    e.text = utf8;
    events_.push_back(std::move(e));
}

void UiInput::apply(ImGuiIO& io) {
    if (!keyMapSet_) {
        keyMapSet_ = true;
        const std::pair<int, int> map[] = {
            {ImGuiKey_Tab, GLFW_KEY_TAB},       {ImGuiKey_LeftArrow, GLFW_KEY_LEFT}, {ImGuiKey_RightArrow, GLFW_KEY_RIGHT},
            {ImGuiKey_UpArrow, GLFW_KEY_UP},    {ImGuiKey_DownArrow, GLFW_KEY_DOWN}, {ImGuiKey_PageUp, GLFW_KEY_PAGE_UP},
            {ImGuiKey_PageDown, GLFW_KEY_PAGE_DOWN}, {ImGuiKey_Home, GLFW_KEY_HOME}, {ImGuiKey_End, GLFW_KEY_END},
            {ImGuiKey_Insert, GLFW_KEY_INSERT}, {ImGuiKey_Delete, GLFW_KEY_DELETE},  {ImGuiKey_Backspace, GLFW_KEY_BACKSPACE},
            {ImGuiKey_Space, GLFW_KEY_SPACE},   {ImGuiKey_Enter, GLFW_KEY_ENTER},    {ImGuiKey_Escape, GLFW_KEY_ESCAPE},
            {ImGuiKey_KeyPadEnter, GLFW_KEY_KP_ENTER}, {ImGuiKey_A, GLFW_KEY_A},     {ImGuiKey_C, GLFW_KEY_C},
            {ImGuiKey_V, GLFW_KEY_V},           {ImGuiKey_X, GLFW_KEY_X},            {ImGuiKey_Y, GLFW_KEY_Y},
            {ImGuiKey_Z, GLFW_KEY_Z}};
        for (auto [imgui, glfw] : map) io.KeyMap[imgui] = glfw;
    }
    io.MouseWheel = 0.0f;
    // Everything up to and including the first state change of a button or key (ImGui samples state per frame).
    while (!events_.empty()) {
        const Event e = std::move(events_.front());
        events_.pop_front();
        bool change = false;
        switch (e.kind) {
            case Event::Move: change = mouse_ != e.position; mouse_ = e.position; break;
            case Event::Button: change = buttons_[e.code] != e.down; buttons_[e.code] = e.down; break;
            case Event::Wheel: io.MouseWheel += e.amount; break;
            case Event::Key: change = keys_[e.code] != e.down; keys_[e.code] = e.down; break;
            case Event::Char: io.AddInputCharactersUTF8(e.text.c_str()); break;
        }
        if (change) break;
    }
    io.MousePos = ImVec2(mouse_.x, mouse_.y);
    for (int i = 0; i < 5; ++i) io.MouseDown[i] = buttons_[i];
    for (int i = 0; i < 512; ++i) io.KeysDown[i] = keys_[i];
    io.KeyCtrl = keys_[GLFW_KEY_LEFT_CONTROL] || keys_[GLFW_KEY_RIGHT_CONTROL];
    io.KeyShift = keys_[GLFW_KEY_LEFT_SHIFT] || keys_[GLFW_KEY_RIGHT_SHIFT];
    io.KeyAlt = keys_[GLFW_KEY_LEFT_ALT] || keys_[GLFW_KEY_RIGHT_ALT];
    io.KeySuper = keys_[GLFW_KEY_LEFT_SUPER] || keys_[GLFW_KEY_RIGHT_SUPER];
}

}  // namespace facet::editor
