#pragma once
// Hot reload: watches the model file and recompiles it when it changes. The file's stamp
// (device, inode, size, modification time in nanoseconds, from stat(2)) is compared on every
// poll, which is cheap enough to do once a frame; a changed stamp whose text is the same as
// the last text read (a `touch`) is no change.

#include <optional>
#include <string>

#include "hf2glsl/compile.hpp"

namespace hf::viewer {

/// What one read and compile of the model file gave.
struct ModelLoad {
    /// Why the file could not be read ("cannot open model file '...': ..."); empty when it was.
    std::string read_error;
    /// The compiler's errors and warnings as printed (file:line:col: ... with the source line
    /// and a caret); empty when there were none.
    std::string diagnostics;
    /// The compiled model when the file was read and compiled without errors.
    std::optional<CompileResult> model;
};

/// The model file of one viewer and what was last read from it.
class ModelWatcher {
  public:
    /// Watches `path`, compiled with `options` (the object to pick; GLSL is emitted unless
    /// set_glsl says otherwise).
    ModelWatcher(std::string path, CompileOptions options);

    /// Compiles from now on with GLSL emitted or not (the CPU reference's pictures need none),
    /// and checked by glslang or not.
    void set_glsl(bool emit, bool validate) {
        options_.emit_glsl = emit;
        options_.validate_glsl = validate;
    }

    /// Reads and compiles the file now, and remembers its stamp and text.
    ModelLoad load();

    /// Checks the file: nullopt when its stamp and text are as at the last load() or poll()
    /// (also while the file is missing, as for a moment when an editor saves by renaming),
    /// otherwise what reading and compiling it gave.
    std::optional<ModelLoad> poll();

    /// The watched file, as given.
    const std::string& path() const { return path_; }

  private:
    /// stat(2) fields that change when the file is written or replaced.
    struct Stamp {
        unsigned long long device = 0;
        unsigned long long inode = 0;
        long long size = 0;
        long long modified_ns = 0;
        bool operator==(const Stamp&) const = default;
    };

    /// The stamp of the file now; nullopt when it cannot be stat'ed.
    std::optional<Stamp> stamp() const;

    std::string path_;
    CompileOptions options_;
    std::optional<Stamp> last_stamp_;
    /// The text of the last read, or nullopt before the first or after a failed read.
    std::optional<std::string> last_text_;
};

} // namespace hf::viewer
