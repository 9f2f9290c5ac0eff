/* lit_color_material_diffuse: glColorMaterial(GL_FRONT, GL_DIFFUSE) with
 * GL_COLOR_MATERIAL enabled, so glColor sets the diffuse reflectance only.
 * The ambient material stays the default 0.2 grey, so the shadowed sides are
 * grey, not tinted.
 * The scene is in lit_color_material_scene.h. */
#include <GL/glut.h>

#define TRACKED_MATERIAL GL_DIFFUSE
#define WINDOW_TITLE "color material diffuse"

static void fixed_material(void)
{
    static const GLfloat white[] = { 1.0, 1.0, 1.0, 1.0 };

    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0);
}

#include "lit_color_material_scene.h"
