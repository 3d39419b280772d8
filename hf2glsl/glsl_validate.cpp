// glslang front end as a library: compile and link one fragment shader.

#include "hf2glsl/glsl_validate.hpp"

#include <mutex>

#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>

namespace hf {

GlslCheck validate_glsl_fragment(const std::string& full_source) {
    static std::once_flag initialised;
    std::call_once(initialised, [] { glslang::InitializeProcess(); });

    constexpr int k_default_version = 450;
    constexpr EShMessages k_messages = EShMsgDefault;

    glslang::TShader shader(EShLangFragment);
    const char* text = full_source.c_str();
    shader.setStrings(&text, 1);
    if (!shader.parse(GetDefaultResources(), k_default_version, ECoreProfile, false, false,
                      k_messages)) {
        return {false, std::string(shader.getInfoLog()) + shader.getInfoDebugLog()};
    }
    glslang::TProgram program;
    program.addShader(&shader);
    if (!program.link(k_messages)) {
        return {false, std::string(program.getInfoLog()) + program.getInfoDebugLog()};
    }
    return {true, ""};
}

} // namespace hf
