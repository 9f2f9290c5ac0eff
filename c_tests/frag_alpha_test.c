/* frag_alpha_test: glAlphaFunc with every comparison on smooth alpha ramps.
 * Eight horizontal bands each carry an alpha ramp from 0 (left) to 1 (right);
 * each band uses a different function against 0.5 (GL_EQUAL against an exact
 * flat alpha). The right column mixes the alpha test with blending and the
 * depth test: a discarded fragment must not write depth. */
#include <GL/glut.h>

static void ramp_band(float y0, float y1)
{
    glBegin(GL_QUADS);
    glColor4f(1.0, 0.2, 0.2, 0.0); glVertex2f(-1.0, y0);
    glColor4f(0.2, 1.0, 0.4, 1.0); glVertex2f(0.4, y0);
    glColor4f(0.2, 0.4, 1.0, 1.0); glVertex2f(0.4, y1);
    glColor4f(1.0, 1.0, 0.2, 0.0); glVertex2f(-1.0, y1);
    glEnd();
}

static void display(void)
{
    static const GLenum funcs[8] = { GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL,
                                     GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS };
    int i;
    glClearColor(0.1, 0.1, 0.1, 1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_ALPHA_TEST);
    for (i = 0; i < 8; i++) {
        float y0 = 1.0f - (i + 1) * 0.25f;
        glAlphaFunc(funcs[i], 0.5);
        ramp_band(y0 + 0.02f, y0 + 0.23f);
    }
    /* GL_EQUAL on a flat alpha that is exactly the reference */
    glAlphaFunc(GL_EQUAL, 0.5);
    glColor4f(1.0, 1.0, 1.0, 0.5);
    glRectf(-0.9, 0.52, -0.5, 0.56);

    /* right column: alpha-tested, blended, depth-tested disc of quads */
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glAlphaFunc(GL_GREATER, 0.3);
    glBegin(GL_TRIANGLES);
    glColor4f(1.0, 0.5, 0.0, 0.0); glVertex3f(0.45, -0.9, -0.5);
    glColor4f(1.0, 0.5, 0.0, 1.0); glVertex3f(0.95, -0.9, -0.5);
    glColor4f(1.0, 0.5, 0.0, 0.6); glVertex3f(0.7, 0.9, -0.5);
    glEnd();
    glAlphaFunc(GL_ALWAYS, 0.0);
    glColor4f(0.0, 0.6, 1.0, 0.8);
    glBegin(GL_QUADS);
    glVertex3f(0.5, -0.5, 0.0); glVertex3f(0.9, -0.5, 0.0);
    glVertex3f(0.9, 0.5, 0.0); glVertex3f(0.5, 0.5, 0.0);
    glEnd();
    glFlush();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGBA | GLUT_DEPTH);
    glutInitWindowSize(256, 256);
    glutCreateWindow("alpha test");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
