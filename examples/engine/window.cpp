// The GLFW window (built when CMake finds glfw3).
#include <GLFW/glfw3.h>

#include "context.h"

namespace engine {

namespace {

std::string glfw_error() {
  const char* what = nullptr;
  glfwGetError(&what);
  return what ? what : "unknown GLFW error";
}

class WindowContext : public Context {
 public:
  ~WindowContext() override {
    if (window_) glfwDestroyWindow(window_);
    glfwTerminate();
  }
  bool create(Profile profile, int width, int height, std::string* error) {
    if (!glfwInit()) {
      *error = "no window: " + glfw_error();
      return false;
    }
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
    glfwWindowHint(GLFW_OPENGL_PROFILE, profile == Profile::Core ? GLFW_OPENGL_CORE_PROFILE : GLFW_OPENGL_COMPAT_PROFILE);
    glfwWindowHint(GLFW_RESIZABLE, GLFW_FALSE);
    window_ = glfwCreateWindow(width, height, "shadekit engine example", nullptr, nullptr);
    if (!window_) {
      *error = "no window: " + glfw_error();
      return false;
    }
    glfwMakeContextCurrent(window_);
    glfwSwapInterval(1);
    return true;
  }
  bool present() override {
    glfwSwapBuffers(window_);
    glfwPollEvents();
    return !glfwWindowShouldClose(window_);
  }

 private:
  GLFWwindow* window_ = nullptr;
};

}  // namespace

std::unique_ptr<Context> make_window_context(Profile profile, int width, int height, std::string* error) {
  auto c = std::make_unique<WindowContext>();
  if (!c->create(profile, width, height, error)) return nullptr;
  return c;
}

}  // namespace engine
