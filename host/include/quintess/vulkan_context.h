// Former name of quintess/vk_context.h.
#pragma once
#include "quintess/vk_context.h"
