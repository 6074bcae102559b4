// quintess — composable GLSL and run-time compilation to SPIR-V (glslang's library).
//
// A renderer that wants its own stages (its own fragment shading, its own outputs) composes
// them from quintess's GLSL, which the library carries as text:
//   quintess_shared.h      constants and std430 layouts (GpuTessParams, GpuTessVertex, ...)
//   quintess_buffers.glsl  patch-table storage buffers (set 0, bindings 0 and 1), qtFetchPatch
//   quintess_eval.glsl     qtEvaluate: position, derivatives, normal of every patch type
//   quintess_tess.glsl     tessellation levels (needs push constants named qtParams)
//   tess.*, tess_*.tese    the complete stages of gpu_tessellation.h, to copy or include
// and compiles the result with compileGlsl, where `#include "quintess_eval.glsl"` resolves to
// the embedded text (stage sources need `#extension GL_GOOGLE_include_directive : require`).
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "quintess/status.h"

namespace quintess {

/// One embedded GLSL file of shaders/ (name = file name).
struct GlslSource {
    /// File name, as used in `#include "name"`.
    std::string_view name;
    /// The GLSL text.
    std::string_view text;
};

/// Every GLSL file of shaders/ (stages and includes) as text.
std::span<const GlslSource> embeddedGlslSources();
/// The text of one of them; empty if there is none of that name.
std::string_view findEmbeddedGlsl(std::string_view name);

/// Pipeline stage a GLSL source is compiled for.
enum class ShaderStage { Vertex, TessControl, TessEvaluation, Geometry, Fragment, Compute };

/// Options of compileGlsl.
struct GlslCompileOptions {
    /// Extra files for \#include "name", searched before the embedded ones.
    std::vector<GlslSource> includes;
    /// Preprocessor definitions (name, value), as if \#define'd before the source.
    std::vector<std::pair<std::string, std::string>> defines;
};

/// Compiles GLSL (#version 450 and up) to SPIR-V for Vulkan 1.1. On failure the error holds
/// glslang's messages, each as "<sourceName or include name>:<line>: <message>".
Result<std::vector<uint32_t>> compileGlsl(ShaderStage stage, std::string_view source,
                                          std::string_view sourceName,
                                          const GlslCompileOptions& options = {});

} // namespace quintess
