// Former name of quintess/vk_glsl_compiler.h.
#pragma once
#include "quintess/vk_glsl_compiler.h"
