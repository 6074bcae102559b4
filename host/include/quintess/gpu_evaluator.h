// Former name of quintess/vk_evaluator.h.
#pragma once
#include "quintess/vk_evaluator.h"
#include "quintess/vk_resources.h"
