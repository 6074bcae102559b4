// quintess — every Vulkan resource helper (buffers, commands, targets, shaders, pipelines).
#pragma once

#include "quintess/vk_buffers.h"
#include "quintess/vk_commands.h"
#include "quintess/vk_pipelines.h"
#include "quintess/vk_shaders.h"
#include "quintess/vk_targets.h"
