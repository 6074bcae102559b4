// quintess — body of the geometry capture stages: appends each primitive the tessellator
// produced (as the evaluation stage computed it) to the primitive capture buffer. Nothing is
// emitted: the capture pipeline is for `quintess tessellate`, not for display.
// Include after defining QUINTESS_CAPTURE_CORNERS (3 triangles, 2 lines) and the input layout.
#include "quintess_shared.h"

layout(std430, set = 0, binding = QUINTESS_BINDING_PRIMITIVES) buffer QtPrimitives {
    uint qtPrimitiveCount;
    uint qtPrimitiveCapacity;
    uint qtPrimitivePad0, qtPrimitivePad1;
    GpuTessPrimitive qtPrimitives[];
};

layout(location = 0) in vec3 qtWorldPosition[];
layout(location = 1) in vec3 qtWorldNormal[];
layout(location = 2) in vec3 qtCaptureTessCoord[];
layout(location = 3) flat in uint qtCapturePatch[];

void main() {
    uint slot = atomicAdd(qtPrimitiveCount, 1u);
    if (slot >= qtPrimitiveCapacity) return;
    GpuTessPrimitive p;
    for (int i = 0; i < 3; ++i) {
        int c = min(i, QUINTESS_CAPTURE_CORNERS - 1);
        p.position[i] = vec4(qtWorldPosition[c], 1.0);
        p.normal[i] = vec4(qtWorldNormal[c], 0.0);
        p.tessCoord[i] = vec4(qtCaptureTessCoord[c], 0.0);
    }
    p.patchIndex = qtCapturePatch[0];
    p.pad0 = 0u;
    p.pad1 = 0u;
    p.pad2 = 0u;
    qtPrimitives[slot] = p;
}
