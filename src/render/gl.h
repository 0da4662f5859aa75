// OpenGL 4.5 core entry points. libglvnd's libOpenGL exports every core function and
// dispatches to whichever context (EGL or GLX) is current, so no loader is needed.
#pragma once

#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/glcorearb.h>
