// Former name of quintess/vk_tessellation.h.
#pragma once
#include "quintess/vk_evaluator.h"
#include "quintess/vk_resources.h"
#include "quintess/vk_tessellation.h"
