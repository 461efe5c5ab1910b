/* freeglut.h: the GLUT 3 API plus freeglut's extensions (fixedgl's headless GLUT). */
#ifndef FIXEDGL_FREEGLUT_H
#define FIXEDGL_FREEGLUT_H
#include "freeglut_std.h"
#include "freeglut_ext.h"
#endif
