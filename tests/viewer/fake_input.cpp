// fake_input ACTION...: sends mouse and keyboard input to the X display $DISPLAY through the
// XTEST extension, for the viewer's test script. libX11 and libXtst are opened at run time
// (only their shared libraries are needed, not their headers). Actions, done in order:
//   move X Y        pointer to (X, Y) on the screen
//   press B         mouse button B down (1 left, 2 middle, 3 right, 4 / 5 wheel up / down)
//   release B       mouse button B up
//   key NAME        press and release the key of X keysym NAME ("1", "t", "Escape", "F12")
//   shift-key NAME  the same with Shift held
//   resize ID W H   resizes window ID (as xwininfo prints it, 0x...) to W x H pixels
// Exits 0 when every action was sent and the server has processed them, 77 when libX11 or
// libXtst cannot be loaded or the display has no XTEST, 2 for a bad action, 1 otherwise.

#include <dlfcn.h>

#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

namespace {

// The few Xlib and XTest entry points used, with their C signatures (Display* as void*).
using XOpenDisplayFn = void* (*)(const char*);
using XCloseDisplayFn = int (*)(void*);
using XSyncFn = int (*)(void*, int);
using XStringToKeysymFn = unsigned long (*)(const char*);
using XKeysymToKeycodeFn = unsigned char (*)(void*, unsigned long);
using XTestQueryExtensionFn = int (*)(void*, int*, int*, int*, int*);
using XTestFakeKeyEventFn = int (*)(void*, unsigned int, int, unsigned long);
using XTestFakeButtonEventFn = int (*)(void*, unsigned int, int, unsigned long);
using XTestFakeMotionEventFn = int (*)(void*, int, int, int, unsigned long);
using XResizeWindowFn = int (*)(void*, unsigned long, unsigned int, unsigned int);

template <typename F> F symbol(void* library, const char* name) {
    return reinterpret_cast<F>(dlsym(library, name));
}

/// Server-side delay before each key press (milliseconds).
constexpr unsigned long k_key_delay_ms = 5;

int usage(const std::string& why) {
    std::cerr << "fake_input: " << why << "\n";
    return 2;
}

} // namespace

int main(int argc, char** argv) {
    void* x11 = dlopen("libX11.so.6", RTLD_NOW);
    void* xtst = dlopen("libXtst.so.6", RTLD_NOW);
    if (x11 == nullptr || xtst == nullptr) {
        std::cerr << "fake_input: cannot load libX11.so.6 and libXtst.so.6\n";
        return 77;
    }
    const auto open_display = symbol<XOpenDisplayFn>(x11, "XOpenDisplay");
    const auto close_display = symbol<XCloseDisplayFn>(x11, "XCloseDisplay");
    const auto sync = symbol<XSyncFn>(x11, "XSync");
    const auto string_to_keysym = symbol<XStringToKeysymFn>(x11, "XStringToKeysym");
    const auto keysym_to_keycode = symbol<XKeysymToKeycodeFn>(x11, "XKeysymToKeycode");
    const auto query_extension = symbol<XTestQueryExtensionFn>(xtst, "XTestQueryExtension");
    const auto fake_key = symbol<XTestFakeKeyEventFn>(xtst, "XTestFakeKeyEvent");
    const auto fake_button = symbol<XTestFakeButtonEventFn>(xtst, "XTestFakeButtonEvent");
    const auto fake_motion = symbol<XTestFakeMotionEventFn>(xtst, "XTestFakeMotionEvent");
    const auto resize_window = symbol<XResizeWindowFn>(x11, "XResizeWindow");
    if (!open_display || !close_display || !sync || !string_to_keysym || !keysym_to_keycode ||
        !query_extension || !fake_key || !fake_button || !fake_motion || !resize_window) {
        std::cerr << "fake_input: libX11 or libXtst lacks a function\n";
        return 77;
    }
    void* display = open_display(nullptr);
    if (display == nullptr) {
        std::cerr << "fake_input: cannot open the display (is DISPLAY set?)\n";
        return 1;
    }
    int event_base = 0;
    int error_base = 0;
    int major = 0;
    int minor = 0;
    if (!query_extension(display, &event_base, &error_base, &major, &minor)) {
        std::cerr << "fake_input: the display has no XTEST extension\n";
        close_display(display);
        return 77;
    }
    const std::vector<std::string> words(argv + 1, argv + argc);
    int status = 0;
    for (std::size_t k = 0; k < words.size() && status == 0; ++k) {
        const std::string& action = words[k];
        const std::size_t operands = action == "move" ? 2 : action == "resize" ? 3 : 1;
        if (k + operands >= words.size()) {
            status = usage("'" + action + "' needs " + std::to_string(operands) + " operand(s)");
            break;
        }
        if (action == "move") {
            fake_motion(display, -1, std::atoi(words[k + 1].c_str()),
                        std::atoi(words[k + 2].c_str()), 0);
        } else if (action == "resize") {
            resize_window(display, std::strtoul(words[k + 1].c_str(), nullptr, 0),
                          static_cast<unsigned int>(std::atoi(words[k + 2].c_str())),
                          static_cast<unsigned int>(std::atoi(words[k + 3].c_str())));
        } else if (action == "press" || action == "release") {
            fake_button(display, static_cast<unsigned int>(std::atoi(words[k + 1].c_str())),
                        action == "press", 0);
        } else if (action == "key" || action == "shift-key") {
            const unsigned long keysym = string_to_keysym(words[k + 1].c_str());
            const unsigned int keycode = keysym == 0 ? 0 : keysym_to_keycode(display, keysym);
            if (keycode == 0) {
                status = usage("unknown key '" + words[k + 1] + "'");
                break;
            }
            const unsigned int shift = keysym_to_keycode(display, string_to_keysym("Shift_L"));
            if (action == "shift-key") {
                fake_key(display, shift, 1, 0);
            }
            // Each press a few milliseconds after the previous event, as a person types:
            // GLFW drops a press with the same X timestamp as the key's last one.
            fake_key(display, keycode, 1, k_key_delay_ms);
            fake_key(display, keycode, 0, 0);
            if (action == "shift-key") {
                fake_key(display, shift, 0, 0);
            }
        } else {
            status = usage("unknown action '" + action + "'");
            break;
        }
        k += operands;
    }
    sync(display, 0);
    close_display(display);
    return status;
}
