/* fog_coord: the fog coordinate (GL 1.4, EXT_fog_coord). With
 * GL_FOG_COORDINATE_SOURCE GL_FOG_COORDINATE, fog takes each vertex's
 * glFogCoord, interpolated, instead of the eye distance. Rows: linear fog
 * with every glFogCoord form (and the EXT names); exp and exp2; negative
 * coordinates; a fog coordinate array (floats, doubles in a buffer object)
 * with glDrawArrays and glDrawElements; a list; then GL_FRAGMENT_DEPTH
 * again, where the coordinates are ignored; and lit, textured quads. */
#define GL_GLEXT_PROTOTYPES
#include <GL/glut.h>
#include <GL/glext.h>

static float cx, cy;

static void cell(int i)
{
    cx = -1.0f + (i % 4) * 0.5f + 0.03f;
    cy = 1.0f - (i / 4 + 1) * 0.5f + 0.03f;
}

/* Unit coordinates map onto the cell (for the arrays). */
static void enter_cell(void)
{
    glPushMatrix();
    glTranslatef(cx, cy, 0);
    glScalef(0.44f, 0.44f, 1);
}

static void quad(const float fog[4])
{
    glBegin(GL_QUADS);
    glColor3f(0.9f, 0.3f, 0.1f); glFogCoordf(fog[0]); glVertex2f(cx, cy);
    glColor3f(0.2f, 0.9f, 0.2f); glFogCoordd(fog[1]); glVertex2f(cx + 0.44f, cy);
    {
        GLfloat f = fog[2];
        GLdouble d = fog[3];
        glColor3f(0.9f, 0.9f, 0.2f); glFogCoordfv(&f); glVertex2f(cx + 0.44f, cy + 0.44f);
        glColor3f(0.3f, 0.3f, 0.9f); glFogCoorddvEXT(&d); glVertex2f(cx, cy + 0.44f);
    }
    glEnd();
}

static void display(void)
{
    static const float ramp[4] = {0.0f, 2.0f, 6.0f, 10.0f};
    static const float flat_mid[4] = {5.0f, 5.0f, 5.0f, 5.0f};
    static const float negative[4] = {-8.0f, -2.0f, 3.0f, -5.0f};
    static const float small[4] = {0.0f, 0.5f, 1.0f, 2.5f};
    static const GLfloat fog_color[4] = {0.5f, 0.5f, 0.6f, 1.0f};
    static const GLfloat pos[8] = {0, 0, 1, 0, 1, 1, 0, 1};
    static const GLfloat fog_f[4] = {9.0f, 1.0f, 4.0f, 7.0f};
    static const GLdouble fog_d[4] = {1.0, 9.0, 3.0, 0.0};
    static const GLubyte indices[4] = {0, 1, 2, 3};
    GLuint buffer;
    glClearColor(0.1f, 0.1f, 0.1f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_FOG);
    glFogfv(GL_FOG_COLOR, fog_color);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 0.0f);
    glFogf(GL_FOG_END, 10.0f);
    glFogi(GL_FOG_COORDINATE_SOURCE, GL_FOG_COORDINATE);
    cell(0); quad(ramp);
    cell(1); quad(flat_mid);
    glFogiv(GL_FOG_COORDINATE_SOURCE_EXT, (const GLint[]){GL_FOG_COORDINATE_EXT});
    cell(2); quad(negative);
    glFogf(GL_FOG_END, 3.0f);
    cell(3); quad(small);
    glFogf(GL_FOG_END, 10.0f);
    glFogi(GL_FOG_MODE, GL_EXP);
    glFogf(GL_FOG_DENSITY, 0.3f);
    cell(4); quad(ramp);
    glFogi(GL_FOG_MODE, GL_EXP2);
    cell(5); quad(ramp);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    /* Arrays. */
    glMatrixMode(GL_MODELVIEW);
    cell(6);
    enter_cell();
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_FOG_COORDINATE_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, pos);
    glFogCoordPointer(GL_FLOAT, 0, fog_f);
    glColor3f(0.9f, 0.2f, 0.6f);
    glDrawArrays(GL_QUADS, 0, 4);
    glPopMatrix();
    cell(7);
    enter_cell();
    glGenBuffers(1, &buffer);
    glBindBuffer(GL_ARRAY_BUFFER, buffer);
    glBufferData(GL_ARRAY_BUFFER, sizeof fog_d, fog_d, GL_STATIC_DRAW);
    glFogCoordPointerEXT(GL_DOUBLE, 0, (const GLvoid *)0);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glDrawElements(GL_QUADS, 4, GL_UNSIGNED_BYTE, indices);
    glDeleteBuffers(1, &buffer);
    glPopMatrix();
    glDisableClientState(GL_FOG_COORDINATE_ARRAY);
    /* glArrayElement sets the current fog coordinate too. */
    cell(8);
    enter_cell();
    glEnableClientState(GL_FOG_COORDINATE_ARRAY);
    glFogCoordPointer(GL_FLOAT, 0, fog_f);
    glBegin(GL_QUADS);
    glArrayElement(3); glArrayElement(2); glArrayElement(1); glArrayElement(0);
    glEnd();
    glDisableClientState(GL_FOG_COORDINATE_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
    glPopMatrix();
    /* A list keeps the coordinates given while it was compiled. */
    cell(9);
    glNewList(1, GL_COMPILE);
    quad(ramp);
    glEndList();
    glFogCoordf(0.0f);
    glCallList(1);
    /* Flat shading interpolates the fog coordinate all the same. */
    glShadeModel(GL_FLAT);
    cell(10); quad(negative);
    glShadeModel(GL_SMOOTH);
    /* The fragment depth again: the coordinates given do not matter. */
    glFogi(GL_FOG_COORDINATE_SOURCE, GL_FRAGMENT_DEPTH);
    glFogf(GL_FOG_START, 0.0f);
    glFogf(GL_FOG_END, 1.0f);
    cell(11); quad(ramp);
    /* Lit quads with fog coordinates. */
    glFogi(GL_FOG_COORDINATE_SOURCE, GL_FOG_COORDINATE);
    glFogf(GL_FOG_END, 10.0f);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_COLOR_MATERIAL);
    glNormal3f(0, 0, 1);
    cell(12); quad(ramp);
    cell(13); quad(negative);
    glDisable(GL_LIGHTING);
    glDisable(GL_FOG);
    cell(14); quad(ramp);
    glFlush();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
    glutInitWindowSize(256, 256);
    glutCreateWindow("fog coordinate");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
