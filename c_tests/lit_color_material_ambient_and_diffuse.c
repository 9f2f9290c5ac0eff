/* lit_color_material_ambient_and_diffuse: glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE) with
 * GL_COLOR_MATERIAL enabled, so glColor sets both the ambient and the diffuse reflectance (the common case).
 * Lit and shadowed sides are both tinted; the highlight stays white.
 * The scene is in lit_color_material_scene.h. */
#include <GL/glut.h>

#define TRACKED_MATERIAL GL_AMBIENT_AND_DIFFUSE
#define WINDOW_TITLE "color material ambient_and_diffuse"

static void fixed_material(void)
{
    static const GLfloat white[] = { 1.0, 1.0, 1.0, 1.0 };

    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0);
}

#include "lit_color_material_scene.h"
