// Pulls in the GL enum and PFN...PROC type headers without linking any GL library.
// Include this (not <GL/gl.h> directly) in the gl/ layer; calls go through sk::gl::Functions.
#pragma once
#include <GL/gl.h>
#include <GL/glext.h>
