/* lit_color_material_specular: glColorMaterial(GL_FRONT, GL_SPECULAR) with
 * GL_COLOR_MATERIAL enabled, so glColor sets the specular reflectance only.
 * Diffuse and ambient stay grey: only the highlights take the colours.
 * The scene is in lit_color_material_scene.h. */
#include <GL/glut.h>

#define TRACKED_MATERIAL GL_SPECULAR
#define WINDOW_TITLE "color material specular"

static void fixed_material(void)
{
    static const GLfloat grey[] = { 0.5, 0.5, 0.5, 1.0 };

    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, grey);
    glMaterialf(GL_FRONT, GL_SHININESS, 12.0);
}

#include "lit_color_material_scene.h"
