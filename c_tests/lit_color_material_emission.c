/* lit_color_material_emission: glColorMaterial(GL_FRONT, GL_EMISSION) with
 * GL_COLOR_MATERIAL enabled, so glColor sets the emission.
 * The emitted colour adds to a grey lit surface and saturates on the lit side.
 * The scene is in lit_color_material_scene.h. */
#include <GL/glut.h>

#define TRACKED_MATERIAL GL_EMISSION
#define WINDOW_TITLE "color material emission"

static void fixed_material(void)
{
    static const GLfloat grey[] = { 0.5, 0.5, 0.5, 1.0 };
    static const GLfloat white[] = { 1.0, 1.0, 1.0, 1.0 };

    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, grey);
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0);
}

#include "lit_color_material_scene.h"
