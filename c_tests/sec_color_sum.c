/* sec_color_sum: the secondary colour (GL 1.4, EXT_secondary_color) and
 * GL_COLOR_SUM. With lighting off and GL_COLOR_SUM on, the interpolated
 * secondary colour's RGB is added after texturing and before fog (GL 1.4
 * section 3.9); with GL_COLOR_SUM off it is ignored. Cells: every
 * glSecondaryColor3 form (and the EXT names) on smooth quads; GL_COLOR_SUM
 * off; flat shading; over a GL_MODULATE texture; under fog; a secondary
 * colour array (unsigned bytes and floats, one in a buffer object) drawn with
 * glDrawArrays and glArrayElement; from a display list; lighting on, where the
 * separate specular colour (or, with GL_SINGLE_COLOR, black) is the secondary whatever
 * GL_COLOR_SUM says. */
#define GL_GLEXT_PROTOTYPES
#include <GL/glut.h>
#include <GL/glext.h>

static float cx, cy;

static void cell(int i)
{
    cx = -1.0f + (i % 4) * 0.5f + 0.03f;
    cy = 1.0f - (i / 4 + 1) * 0.5f + 0.03f;
}

static void vtx(float u, float v)
{
    glTexCoord2f(u, v);
    glVertex2f(cx + 0.44f * u, cy + 0.44f * v);
}

/* A smooth quad: primary colours from dark, the secondary set before each vertex by `sec`. */
static void quad(void (*sec)(int))
{
    glBegin(GL_QUADS);
    sec(0); glColor3f(0.2f, 0.1f, 0.1f); vtx(0, 0);
    sec(1); glColor3f(0.1f, 0.3f, 0.1f); vtx(1, 0);
    sec(2); glColor3f(0.1f, 0.1f, 0.4f); vtx(1, 1);
    sec(3); glColor3f(0.3f, 0.3f, 0.0f); vtx(0, 1);
    glEnd();
}

static void sec_f(int k) { glSecondaryColor3f(k == 0 ? 0.8f : 0.1f, k == 1 ? 0.7f : 0.2f, k >= 2 ? 0.6f : 0.0f); }
static void sec_ub(int k) { glSecondaryColor3ub(k * 60, 200 - k * 50, 90); }
static void sec_b(int k) { glSecondaryColor3b(k * 30, 100 - k * 20, -20 + k * 30); }
static void sec_mixed(int k)
{
    static const GLshort sv[3] = {20000, 5000, 12000};
    static const GLint iv[3] = {2000000000, 300000000, 1000000000};
    static const GLushort usv[3] = {60000, 20000, 5000};
    static const GLuint uiv[3] = {4000000000u, 1000000000u, 3000000000u};
    static const GLdouble dv[3] = {0.3, 0.9, 0.4};
    static const GLfloat fv[3] = {0.5f, 0.5f, 0.1f};
    static const GLbyte bv[3] = {127, 0, 64};
    static const GLubyte ubv[3] = {10, 250, 130};
    switch (k) {
    case 0: glSecondaryColor3sv(sv); glSecondaryColor3s(sv[0], sv[2], sv[1]); break;
    case 1: glSecondaryColor3iv(iv); glSecondaryColor3iEXT(iv[1], iv[0], iv[2]); break;
    case 2: glSecondaryColor3usv(usv); glSecondaryColor3uiv(uiv); glSecondaryColor3us(1000, 30000, 50000); break;
    default: glSecondaryColor3ui(uiv[2], uiv[1], uiv[0]); glSecondaryColor3dv(dv); glSecondaryColor3d(0.1, 0.6, 0.9);
        glSecondaryColor3fvEXT(fv); glSecondaryColor3bv(bv); glSecondaryColor3ubvEXT(ubv); break;
    }
}

static void draw_array_cell(int buffered)
{
    static const GLfloat pos[8] = {0, 0, 1, 0, 1, 1, 0, 1};
    static const GLubyte sec_ub_array[12] = {255, 0, 0, 0, 255, 0, 0, 0, 255, 128, 128, 128};
    static const GLfloat sec_f_array[12] = {0.1f, 0.5f, 0.9f, 0.9f, 0.5f, 0.1f, 0.5f, 0.9f, 0.1f, 0.0f, 0.0f, 0.0f};
    GLuint buffer;
    int i;
    glMatrixMode(GL_MODELVIEW);
    glPushMatrix();
    glTranslatef(cx, cy, 0);
    glScalef(0.44f, 0.44f, 1);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_SECONDARY_COLOR_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, pos);
    glColor3f(0.1f, 0.1f, 0.1f);
    if (buffered) {
        glGenBuffers(1, &buffer);
        glBindBuffer(GL_ARRAY_BUFFER, buffer);
        glBufferData(GL_ARRAY_BUFFER, sizeof sec_f_array, sec_f_array, GL_STATIC_DRAW);
        glSecondaryColorPointerEXT(3, GL_FLOAT, 0, (const GLvoid *)0);
        glBindBuffer(GL_ARRAY_BUFFER, 0);
        glDrawArrays(GL_QUADS, 0, 4);
        glDeleteBuffers(1, &buffer);
    } else {
        glSecondaryColorPointer(3, GL_UNSIGNED_BYTE, 0, sec_ub_array);
        glBegin(GL_QUADS);
        for (i = 0; i < 4; i++)
            glArrayElement(i);
        glEnd();
    }
    glDisableClientState(GL_SECONDARY_COLOR_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
    glPopMatrix();
}

static void display(void)
{
    static GLubyte checker[8 * 8 * 3];
    static const GLfloat fog_color[4] = {0.0f, 0.0f, 0.3f, 1.0f};
    static const GLfloat white[4] = {1, 1, 1, 1};
    static const GLfloat light_pos[4] = {0.2f, 0.5f, 1.0f, 0.0f};
    int i;
    for (i = 0; i < 64; i++) {
        GLubyte v = ((i / 8 + i % 8) & 1) ? 220 : 60;
        checker[3 * i] = v; checker[3 * i + 1] = v; checker[3 * i + 2] = (GLubyte)(255 - v);
    }
    glClearColor(0.05f, 0.05f, 0.05f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_COLOR_SUM);
    cell(0); quad(sec_f);
    cell(1); quad(sec_ub);
    cell(2); quad(sec_b);
    cell(3); quad(sec_mixed);
    /* Off: the secondary colour is ignored. */
    glDisable(GL_COLOR_SUM);
    cell(4); quad(sec_f);
    glEnable(GL_COLOR_SUM_EXT);
    /* Flat: the provoking (last) vertex's secondary colour. */
    glShadeModel(GL_FLAT);
    cell(5); quad(sec_ub);
    glShadeModel(GL_SMOOTH);
    /* Over a texture, then under fog. */
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 8, 8, 0, GL_RGB, GL_UNSIGNED_BYTE, checker);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_2D);
    cell(6); quad(sec_f);
    glDisable(GL_TEXTURE_2D);
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, -1.0f);
    glFogf(GL_FOG_END, 1.5f);
    glFogfv(GL_FOG_COLOR, fog_color);
    cell(7); quad(sec_f);
    glDisable(GL_FOG);
    /* Arrays. */
    cell(8); draw_array_cell(0);
    cell(9); draw_array_cell(1);
    /* A list keeps the secondary colours given while it was compiled. */
    cell(10);
    glNewList(1, GL_COMPILE);
    quad(sec_ub);
    glEndList();
    glSecondaryColor3f(0, 0, 0);
    glCallList(1);
    /* Lighting: the separate specular colour is the secondary, with GL_COLOR_SUM or without;
     * with GL_SINGLE_COLOR the secondary colour is zero, GL_COLOR_SUM on or off. */
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, white);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 10.0f);
    glEnable(GL_TEXTURE_2D);
    glNormal3f(0, 0, 1);
    cell(11); quad(sec_f);
    glDisable(GL_COLOR_SUM);
    cell(12); quad(sec_f);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    cell(13); quad(sec_f);
    glEnable(GL_COLOR_SUM);
    cell(14); quad(sec_f);
    glDisable(GL_TEXTURE_2D);
    glDisable(GL_LIGHTING);
    /* Every form once more, smooth. */
    cell(15); quad(sec_mixed);
    glFlush();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
    glutInitWindowSize(256, 256);
    glutCreateWindow("secondary colour");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
