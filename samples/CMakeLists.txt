# Samples: the GLFW viewer and the "embed quintess in your renderer" example.
