#pragma once

// OpenGL 3.3 core entry points come straight from GLVND's libOpenGL (no loader needed): it
// exports every core function and dispatches to the vendor of the current context.
#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/glcorearb.h>
