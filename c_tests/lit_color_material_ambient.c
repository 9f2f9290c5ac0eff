/* lit_color_material_ambient: glColorMaterial(GL_FRONT, GL_AMBIENT) with
 * GL_COLOR_MATERIAL enabled, so glColor sets the ambient reflectance only.
 * The diffuse material stays a fixed grey; ambient light (global 0.3 plus
 * light 0.2) is bright enough that the tint shows in the shadowed parts.
 * The scene is in lit_color_material_scene.h. */
#include <GL/glut.h>

#define TRACKED_MATERIAL GL_AMBIENT
#define WINDOW_TITLE "color material ambient"

static void fixed_material(void)
{
    static const GLfloat grey[] = { 0.5, 0.5, 0.5, 1.0 };
    static const GLfloat white[] = { 1.0, 1.0, 1.0, 1.0 };

    glMaterialfv(GL_FRONT, GL_DIFFUSE, grey);
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0);
}

#include "lit_color_material_scene.h"
