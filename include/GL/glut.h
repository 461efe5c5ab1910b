/* glut.h: GLUT for fixedgl (headless, over OSMesa).
 * The GLUT 3 API with freeglut's extensions; see freeglut_std.h. */
#ifndef FIXEDGL_GLUT_H
#define FIXEDGL_GLUT_H
#include "freeglut_std.h"
#endif
