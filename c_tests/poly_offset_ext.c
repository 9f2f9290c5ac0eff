/* poly_offset_ext: glPolygonOffsetEXT as the GLUT 3.7 examples call it
 * (GL_EXT_polygon_offset, enabled by GL_POLYGON_OFFSET_EXT): its bias is a
 * fraction of the depth range. Mesa 22 no longer offers the extension, so
 * where it is missing this program draws with what older Mesa made of the
 * call, glPolygonOffset(factor, bias * (2^depth_bits - 1)): the two pictures
 * agree when glint converts the bias as Mesa did. Coplanar quads with
 * several biases, a torus with its wireframe pushed in front, and a list
 * that compiles the call. */
#define GL_GLEXT_PROTOTYPES
#include <GL/glut.h>
#include <GL/glext.h>
#include <string.h>

static int have_ext;

static void offset(float factor, float bias)
{
    if (have_ext) {
        glPolygonOffsetEXT(factor, bias);
    } else {
        GLint bits;
        glGetIntegerv(GL_DEPTH_BITS, &bits);
        glPolygonOffset(factor, bias * (float)((1u << bits) - 1u));
    }
}

static void quad(float x0, float y0, float x1, float y1, float z)
{
    glBegin(GL_QUADS);
    glVertex3f(x0, y0, z); glVertex3f(x1, y0, z);
    glVertex3f(x1, y1, z); glVertex3f(x0, y1, z);
    glEnd();
}

static void display(void)
{
    static const float biases[6] = {0.0f, 0.00002f, -0.00002f, 0.001f, -0.001f, -0.0000001f};
    int i;
    have_ext = strstr((const char *)glGetString(GL_EXTENSIONS), "GL_EXT_polygon_offset") != NULL;
    glClearColor(0.1, 0.1, 0.15, 1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1, 1, -1, 1, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    /* Top: a red quad, then a green one at the same depth with each bias: green wins
     * where its offset brings it in front (GL_LESS). */
    for (i = 0; i < 6; i++) {
        float x = -0.95f + i * 0.32f;
        glColor3f(0.9, 0.1, 0.1);
        quad(x, 0.5f, x + 0.28f, 0.95f, 0.1f);
        glEnable(GL_POLYGON_OFFSET_EXT);
        offset(0.0f, biases[i]);
        glColor3f(0.1, 0.9, 0.1);
        quad(x + 0.07f, 0.55f, x + 0.28f, 0.9f, 0.1f);
        glDisable(GL_POLYGON_OFFSET_EXT);
    }
    /* A slanted quad: the factor term, with a small bias. */
    glColor3f(0.2, 0.3, 0.9);
    glBegin(GL_QUADS);
    glVertex3f(-0.95f, 0.05f, -0.6f); glVertex3f(-0.1f, 0.05f, 0.6f);
    glVertex3f(-0.1f, 0.45f, 0.6f); glVertex3f(-0.95f, 0.45f, -0.6f);
    glEnd();
    glEnable(GL_POLYGON_OFFSET_EXT);
    offset(-1.0f, -0.00001f);
    glColor3f(0.9, 0.9, 0.2);
    glBegin(GL_QUADS);
    glVertex3f(-0.7f, 0.1f, -0.6f + 1.2f * 0.25f / 0.85f); glVertex3f(-0.35f, 0.1f, -0.6f + 1.2f * 0.6f / 0.85f);
    glVertex3f(-0.35f, 0.4f, -0.6f + 1.2f * 0.6f / 0.85f); glVertex3f(-0.7f, 0.4f, -0.6f + 1.2f * 0.25f / 0.85f);
    glEnd();
    glDisable(GL_POLYGON_OFFSET_EXT);
    /* A list compiles the call. */
    glNewList(1, GL_COMPILE);
    offset(0.0f, -0.0005f);
    glEndList();
    offset(0.0f, 0.0f);
    glColor3f(0.9, 0.4, 0.0);
    quad(0.1f, 0.05f, 0.9f, 0.45f, -0.2f);
    glEnable(GL_POLYGON_OFFSET_EXT);
    glCallList(1);
    glColor3f(0.0, 0.6, 0.9);
    quad(0.3f, 0.1f, 0.95f, 0.4f, -0.2f);
    glDisable(GL_POLYGON_OFFSET_EXT);
    /* Bottom: a lit torus, offset back as the GLUT examples do, and its wireframe. */
    glPushMatrix();
    glTranslatef(0.0f, -0.5f, 0.0f);
    glRotatef(50, 1, 0, 0);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_POLYGON_OFFSET_EXT);
    offset(1.0f, 0.002f);
    glutSolidTorus(0.1, 0.3, 10, 20);
    glDisable(GL_POLYGON_OFFSET_EXT);
    glDisable(GL_LIGHTING);
    glColor3f(1.0, 1.0, 1.0);
    glutWireTorus(0.1, 0.3, 10, 20);
    glPopMatrix();
    glFlush();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(256, 256);
    glutCreateWindow("polygon offset EXT");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
