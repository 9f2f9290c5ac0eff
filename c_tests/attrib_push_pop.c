/* attrib_push_pop: state changed between glPushAttrib and glPopAttrib is restored, group by
 * group, and state outside the pushed mask is not. Each panel draws the same test strip after a
 * pop, so a wrong restore shows as a changed panel:
 *  - GL_CURRENT_BIT: a colour set inside is replaced by the saved colour;
 *  - GL_ENABLE_BIT: depth test and culling turned on inside are off again;
 *  - GL_LIGHTING_BIT: light colour, material, shade model and GL_LIGHTING itself come back
 *    (the material is drawn with inside the push: Mesa, unlike GL, keeps drawing with a
 *    material set inside the push and popped before any draw, though glGetMaterial says it
 *    was restored);
 *  - GL_DEPTH_BUFFER_BIT: glDepthFunc(GL_GREATER) inside, GL_LESS after;
 *  - GL_POLYGON_BIT: glFrontFace/glCullFace; GL_VIEWPORT_BIT: glViewport;
 *  - GL_SCISSOR_BIT, GL_LINE_BIT, GL_POINT_BIT, GL_COLOR_BUFFER_BIT (clear colour, colour mask),
 *    GL_TRANSFORM_BIT (matrix mode);
 *  - GL_ALL_ATTRIB_BITS nested three deep, and a push/pop recorded in a display list;
 *  - a GL_LINE_BIT push does not restore the point size changed inside it. */
#include <GL/glut.h>

#define W 320
#define H 240

static void panel(int i)
{
    int col = i % 4, row = i / 4;
    glViewport(col * (W / 4), H - (row + 1) * (H / 4), W / 4, H / 4);
}

/* A smooth square, a line and three points: shows colour, shading, line width, point size. */
static void strip(void)
{
    glBegin(GL_QUADS);
    glVertex2f(-0.8, -0.2); glVertex2f(0.2, -0.2); glVertex2f(0.2, 0.8);
    glColor3f(0.2, 0.4, 1.0); glVertex2f(-0.8, 0.8);
    glEnd();
    glColor3f(1.0, 1.0, 1.0);
    glBegin(GL_LINES);
    glVertex2f(-0.8, -0.5); glVertex2f(0.8, -0.45);
    glEnd();
    glBegin(GL_POINTS);
    glVertex2f(0.5, 0.1); glVertex2f(0.5, 0.4); glVertex2f(0.5, 0.7);
    glEnd();
}

static void lit_quad(void)
{
    glBegin(GL_QUADS);
    glNormal3f(0.0, 0.0, 1.0);
    glVertex2f(-0.8, -0.8); glVertex2f(0.8, -0.8); glVertex2f(0.8, 0.8); glVertex2f(-0.8, 0.8);
    glEnd();
}

static void display(void)
{
    static const GLfloat green[] = { 0.1, 1.0, 0.2, 1.0 };
    static const GLfloat mat_red[] = { 1.0, 0.2, 0.2, 1.0 };
    static const GLfloat mat_blue[] = { 0.3, 0.3, 1.0, 1.0 };
    int i;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    /* 0: current colour */
    panel(0);
    glColor3f(1.0, 0.5, 0.0);
    glPushAttrib(GL_CURRENT_BIT);
    glColor3f(0.0, 1.0, 0.0);
    glPopAttrib();
    strip();

    /* 1: enables (a CW quad would be culled, a far quad hidden by depth) */
    panel(1);
    glPushAttrib(GL_ENABLE_BIT);
    glEnable(GL_CULL_FACE);
    glEnable(GL_DEPTH_TEST);
    glPopAttrib();
    glColor3f(0.9, 0.9, 0.3);
    glBegin(GL_TRIANGLES);
    glVertex3f(-0.8, -0.8, 0.0); glVertex3f(-0.8, 0.8, 0.0); glVertex3f(0.8, -0.8, 0.0);
    glEnd();
    glColor3f(0.3, 0.9, 0.9);
    glRectf(-0.3, -0.3, 0.6, 0.6);

    /* 2: lighting, material, shade model */
    panel(2);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, mat_red);
    glPushAttrib(GL_LIGHTING_BIT);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, green);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, mat_blue);
    glShadeModel(GL_FLAT);
    glPushMatrix();
    glTranslatef(0.6, 0.6, 0.0);
    glScalef(0.3, 0.3, 1.0);
    lit_quad();   /* blue under green, inside the push */
    glPopMatrix();
    glPopAttrib();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glPushMatrix();
    glScalef(0.6, 0.6, 1.0);
    lit_quad();   /* red under a white light, not blue under green */
    glPopMatrix();
    glDisable(GL_LIGHTING);
    glDisable(GL_LIGHT0);

    /* 3: depth func */
    panel(3);
    glEnable(GL_DEPTH_TEST);
    glPushAttrib(GL_DEPTH_BUFFER_BIT);
    glDepthFunc(GL_GREATER);
    glDepthMask(GL_FALSE);
    glPopAttrib();
    glColor3f(1.0, 0.3, 0.3); glRectf(-0.8, -0.8, 0.4, 0.4);
    glBegin(GL_QUADS);
    glColor3f(0.3, 1.0, 0.3);
    glVertex3f(-0.4, -0.4, 0.5); glVertex3f(0.8, -0.4, 0.5); glVertex3f(0.8, 0.8, 0.5); glVertex3f(-0.4, 0.8, 0.5);
    glEnd();
    glDisable(GL_DEPTH_TEST);

    /* 4: polygon (front face, cull mode), with culling on outside the push */
    panel(4);
    glEnable(GL_CULL_FACE);
    glPushAttrib(GL_POLYGON_BIT);
    glFrontFace(GL_CW);
    glCullFace(GL_FRONT);
    glPopAttrib();
    glColor3f(0.8, 0.4, 1.0);
    glRectf(-0.8, -0.8, 0.0, 0.0);   /* CCW: kept */
    glRectf(0.8, 0.0, 0.0, 0.8);     /* CW: culled */
    glDisable(GL_CULL_FACE);

    /* 5: viewport */
    panel(5);
    glPushAttrib(GL_VIEWPORT_BIT);
    glViewport(0, 0, 10, 10);
    glDepthRange(0.5, 0.6);
    glPopAttrib();
    glColor3f(1.0, 0.6, 0.0);
    strip();

    /* 6: scissor box and test */
    panel(6);
    glScissor(5 * (W / 4) % W, 0, W, H);
    glPushAttrib(GL_SCISSOR_BIT);
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 0, 3, 3);
    glPopAttrib();
    glColor3f(0.5, 1.0, 0.5);
    strip();

    /* 7: line width restored; the point size, outside GL_LINE_BIT, is not */
    panel(7);
    glPushAttrib(GL_LINE_BIT);
    glLineWidth(5.0);
    glPointSize(4.0);
    glPopAttrib();
    glColor3f(1.0, 0.2, 0.6);
    strip();

    /* 8: point size restored */
    panel(8);
    glPushAttrib(GL_POINT_BIT);
    glPointSize(1.0);
    glPopAttrib();
    glColor3f(0.2, 0.9, 0.9);
    strip();
    glPointSize(1.0);

    /* 9: colour buffer: colour mask and clear colour */
    panel(9);
    glPushAttrib(GL_COLOR_BUFFER_BIT);
    glColorMask(GL_TRUE, GL_FALSE, GL_FALSE, GL_TRUE);
    glClearColor(1.0, 0.0, 0.0, 1.0);
    glPopAttrib();
    glColor3f(0.9, 0.9, 0.9);
    strip();

    /* 10: transform: the matrix mode comes back to modelview */
    panel(10);
    glPushAttrib(GL_TRANSFORM_BIT);
    glMatrixMode(GL_PROJECTION);
    glPopAttrib();
    glPushMatrix();
    glRotatef(30.0, 0.0, 0.0, 1.0);
    glColor3f(0.6, 0.6, 1.0);
    strip();
    glPopMatrix();

    /* 11: GL_ALL_ATTRIB_BITS nested three deep */
    panel(11);
    glColor3f(1.0, 1.0, 0.0);
    glLineWidth(2.0);
    for (i = 0; i < 3; i++) {
        glPushAttrib(GL_ALL_ATTRIB_BITS);
        glColor3f(0.1f * i, 0.0, 1.0);
        glLineWidth(6.0f - i);
        glShadeModel(GL_FLAT);
        glEnable(GL_CULL_FACE);
        glFrontFace(GL_CW);
    }
    for (i = 0; i < 3; i++)
        glPopAttrib();
    strip();
    glLineWidth(1.0);

    /* 12: a push/pop compiled into a list */
    panel(12);
    glNewList(1, GL_COMPILE);
    glPushAttrib(GL_CURRENT_BIT | GL_LINE_BIT);
    glColor3f(0.0, 1.0, 1.0);
    glLineWidth(4.0);
    glRectf(-0.9, -0.9, -0.5, -0.5);
    glBegin(GL_LINES); glVertex2f(-0.9, 0.9); glVertex2f(0.9, 0.9); glEnd();
    glPopAttrib();
    glEndList();
    glColor3f(1.0, 0.4, 0.4);
    glCallList(1);
    strip();

    /* 13: shade model only in GL_LIGHTING_BIT */
    panel(13);
    glPushAttrib(GL_LIGHTING_BIT);
    glShadeModel(GL_FLAT);
    glPopAttrib();
    glColor3f(1.0, 1.0, 1.0);
    strip();

    /* 14: hints (no effect on the image, but must not disturb anything) and the list base */
    panel(14);
    glPushAttrib(GL_HINT_BIT | GL_LIST_BIT);
    glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_NICEST);
    glListBase(1000);
    glPopAttrib();
    glListBase(0);
    glColor3f(0.5, 0.5, 0.5);
    glCallList(1);
    strip();

    /* 15: the colour-buffer pop restored the clear colour: clear a corner with the scissor */
    panel(15);
    glEnable(GL_SCISSOR_TEST);
    glScissor(3 * (W / 4) + 10, 10, 30, 20);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    glColor3f(0.4, 1.0, 0.4);
    strip();

    glFlush();
}

static void init(void)
{
    glClearColor(0.15, 0.15, 0.2, 1.0);
    glPointSize(3.0);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(W, H);
    glutCreateWindow("attrib push pop");
    init();
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
