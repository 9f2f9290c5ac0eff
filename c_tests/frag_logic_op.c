/* frag_logic_op: all sixteen glLogicOp operations. Each cell of a 4x4 grid is
 * a smooth-shaded background, then a second smooth quad drawn with one
 * operation over it (GL_CLEAR ... GL_SET in enum order). The logic op
 * replaces blending while enabled. */
#include <GL/glut.h>

static void display(void)
{
    int i;
    glClearColor(0.0, 0.0, 0.0, 1.0);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_BLEND);                   /* ignored while the logic op is on */
    glBlendFunc(GL_ONE, GL_ONE);
    for (i = 0; i < 16; i++) {
        float x0 = -1.0f + (i % 4) * 0.5f, y0 = 1.0f - (i / 4 + 1) * 0.5f;
        glDisable(GL_COLOR_LOGIC_OP);
        glDisable(GL_BLEND);
        glBegin(GL_QUADS);
        glColor3f(0.0, 0.2, 0.9); glVertex2f(x0 + 0.02f, y0 + 0.02f);
        glColor3f(0.9, 0.1, 0.3); glVertex2f(x0 + 0.48f, y0 + 0.02f);
        glColor3f(0.6, 0.9, 0.0); glVertex2f(x0 + 0.48f, y0 + 0.48f);
        glColor3f(0.2, 0.5, 0.5); glVertex2f(x0 + 0.02f, y0 + 0.48f);
        glEnd();
        glEnable(GL_BLEND);
        glEnable(GL_COLOR_LOGIC_OP);
        glLogicOp(GL_CLEAR + i);
        glBegin(GL_TRIANGLES);
        glColor3f(1.0, 1.0, 0.0); glVertex2f(x0 + 0.1f, y0 + 0.1f);
        glColor3f(0.0, 1.0, 1.0); glVertex2f(x0 + 0.45f, y0 + 0.2f);
        glColor3f(1.0, 0.0, 1.0); glVertex2f(x0 + 0.2f, y0 + 0.45f);
        glEnd();
    }
    glFlush();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
    glutInitWindowSize(256, 256);
    glutCreateWindow("logic op");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
