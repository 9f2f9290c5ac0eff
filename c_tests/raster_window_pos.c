/* raster_window_pos: every glWindowPos2/3 form (core and ARB) places a
 * bitmap or a pixel rectangle at window coordinates, whatever the matrices
 * and the viewport: no transformation, no clipping (a position outside the
 * viewport stays valid and draws what lies inside the window), depth from z
 * in the depth range, the raster colour the current colour even with
 * lighting on, and fog on (which softpipe does not apply to these bitmaps and
 * rectangles, nor does glint). */
#define GL_GLEXT_PROTOTYPES
#include <GL/glut.h>
#include <GL/glext.h>

static GLubyte glyph[16 * 2];
static GLubyte block[10 * 10 * 4];

static void mark(int i)
{
    float c = (i % 7) / 6.0f;
    glColor3f(1.0f - c, 0.3f + 0.7f * c, (i % 3) * 0.5f);
}

static void bitmap(void)
{
    glBitmap(16, 16, 0, 0, 0, 0, glyph);
}

static void display(void)
{
    int i = 0;
    GLint iv[3];
    GLshort sv[3];
    GLfloat fv[3];
    GLdouble dv[3];
    glClearColor(0.1, 0.1, 0.2, 1.0);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    /* Matrices and a viewport that glRasterPos would use, and glWindowPos ignores. */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-3, 3, -3, 3, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glRotatef(30, 0, 0, 1);
    glViewport(40, 40, 100, 100);

    /* Row 1: the 2-component forms. */
    mark(i++); glWindowPos2i(4, 230); bitmap();
    mark(i++); iv[0] = 24; iv[1] = 230; glWindowPos2iv(iv); bitmap();
    mark(i++); glWindowPos2s(44, 230); bitmap();
    mark(i++); sv[0] = 64; sv[1] = 230; glWindowPos2sv(sv); bitmap();
    mark(i++); glWindowPos2f(84.5f, 230.25f); bitmap();
    mark(i++); fv[0] = 104.7f; fv[1] = 229.6f; glWindowPos2fv(fv); bitmap();
    mark(i++); glWindowPos2d(124.0, 230.0); bitmap();
    mark(i++); dv[0] = 144.0; dv[1] = 230.0; glWindowPos2dv(dv); bitmap();
    mark(i++); glWindowPos2iARB(164, 230); bitmap();
    mark(i++); glWindowPos2fvARB(fv); glBitmap(16, 16, 0, 0, 0, 0, glyph);
    /* Outside the viewport, and partly outside the window: still valid. */
    mark(i++); glWindowPos2i(248, 236); bitmap();
    mark(i++); glWindowPos2i(-8, 200); bitmap();

    /* Row 2: depth. A quad at window depth 0.5 covers the right half; rectangles drawn at
     * z 0.25 pass in front of it, at z 0.75 stay behind (depth range 0..1 here, then 0.2..0.6). */
    glViewport(0, 0, 256, 256);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_DEPTH_TEST);
    glColor3f(0.4, 0.4, 0.4);
    glRectf(0.0, 0.0, 1.0, 0.6);  /* z 0 in NDC: window depth 0.5 */
    glWindowPos3i(100, 140, 0); glDrawPixels(10, 10, GL_RGBA, GL_UNSIGNED_BYTE, block);
    iv[0] = 130; iv[1] = 140; iv[2] = 1; glWindowPos3iv(iv); glDrawPixels(10, 10, GL_RGBA, GL_UNSIGNED_BYTE, block);
    glWindowPos3s(145, 140, 0); glDrawPixels(10, 10, GL_RGBA, GL_UNSIGNED_BYTE, block);
    sv[0] = 160; sv[1] = 140; sv[2] = 1; glWindowPos3sv(sv); glDrawPixels(10, 10, GL_RGBA, GL_UNSIGNED_BYTE, block);
    glWindowPos3f(175, 140, 0.25f); glDrawPixels(10, 10, GL_RGBA, GL_UNSIGNED_BYTE, block);
    fv[0] = 190; fv[1] = 140; fv[2] = 0.75f; glWindowPos3fv(fv); glDrawPixels(10, 10, GL_RGBA, GL_UNSIGNED_BYTE, block);
    glWindowPos3d(205, 140, 0.49); glDrawPixels(10, 10, GL_RGBA, GL_UNSIGNED_BYTE, block);
    dv[0] = 220; dv[1] = 140; dv[2] = 0.51; glWindowPos3dv(dv); glDrawPixels(10, 10, GL_RGBA, GL_UNSIGNED_BYTE, block);
    /* z outside [0, 1] is clamped: -3 is 0 (in front), 7 is 1 (behind). */
    glWindowPos3fARB(235, 140, -3.0f); glDrawPixels(10, 10, GL_RGBA, GL_UNSIGNED_BYTE, block);
    glWindowPos3dARB(235, 155, 7.0); glDrawPixels(10, 10, GL_RGBA, GL_UNSIGNED_BYTE, block);
    /* A depth range maps z: 0.5 becomes 0.4, in front of the quad's 0.5 (drawn before the
     * range changed). */
    glDepthRange(0.2, 0.6);
    glWindowPos3f(175, 160, 0.5f); glDrawPixels(10, 10, GL_RGBA, GL_UNSIGNED_BYTE, block);
    glWindowPos3f(190, 160, 0.9f); glDrawPixels(10, 10, GL_RGBA, GL_UNSIGNED_BYTE, block);
    glDepthRange(0.0, 1.0);
    glDisable(GL_DEPTH_TEST);

    /* Row 3: lighting does not colour the window position; then fog, at three depths. */
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glColor3f(0.9, 0.6, 0.1);
    glWindowPos2i(10, 90); bitmap();
    glRasterPos2f(-0.7f, -0.3f); bitmap();  /* lit: the material's colour */
    glDisable(GL_LIGHTING);
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 0.0f);
    glFogf(GL_FOG_END, 1.0f);
    {
        GLfloat fog[4] = {0.0, 0.8, 0.0, 1.0};
        glFogfv(GL_FOG_COLOR, fog);
    }
    glColor3f(1.0, 0.0, 1.0);
    glWindowPos3f(70, 90, 0.0f); bitmap();
    glWindowPos3f(90, 90, 0.5f); bitmap();
    glWindowPos3f(110, 90, 1.0f); bitmap();
    glWindowPos3f(130, 90, 0.5f); glDrawPixels(10, 10, GL_RGBA, GL_UNSIGNED_BYTE, block);
    glDisable(GL_FOG);

    /* Row 4: glBitmap's move after a window position; the valid bit after an invalid
     * glRasterPos is restored by glWindowPos. */
    glColor3f(1, 1, 1);
    glWindowPos2i(10, 40);
    for (i = 0; i < 6; i++)
        glBitmap(16, 16, 0, 0, 20, 3, glyph);
    glRasterPos2f(5.0f, 5.0f);  /* outside: invalid */
    bitmap();                   /* draws nothing */
    glWindowPos2i(150, 40);
    bitmap();
    glFlush();
}

int main(int argc, char **argv)
{
    int i;
    for (i = 0; i < 32; i++)
        glyph[i] = (i & 2) ? 0xF0 : 0x3C;
    for (i = 0; i < 100; i++) {
        block[4 * i] = (GLubyte)(25 * (i % 10));
        block[4 * i + 1] = (GLubyte)(25 * (i / 10));
        block[4 * i + 2] = 200;
        block[4 * i + 3] = 255;
    }
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGBA | GLUT_DEPTH);
    glutInitWindowSize(256, 256);
    glutCreateWindow("window pos");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
