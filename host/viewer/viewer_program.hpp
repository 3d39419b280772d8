#pragma once
// The viewer's small programs (the present blit, the H overlay): a vertex and a fragment shader
// of glsl/, built into one program.

#include <optional>
#include <string>

#include "host/gl/gl_object.hpp"

namespace hf::viewer {

/// Builds the program of glsl/ files `vertex_file` and `fragment_file` ("render/present.frag").
/// Returns nullopt and sets `error` when a file is missing ("the viewer's <what> shaders are
/// missing: ...") or the program does not build ("the <what> shaders did not build: <log>").
std::optional<host::GlProgram> build_viewer_program(const host::GlFunctions& gl,
                                                    const char* vertex_file,
                                                    const char* fragment_file,
                                                    const std::string& what, std::string& error);

} // namespace hf::viewer
