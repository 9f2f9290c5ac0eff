/* spheres: 25 lit spheres in a 5x5 grid, drawn the way a lecture shows it: each sphere is
 * STACKS bands of GL_QUAD_STRIP, glNormal3f + glVertex3f per vertex, computed with sin/cos
 * every frame. 640x480, one directional light (or 8 lights with -DLIGHTS=8), GL_SMOOTH unless
 * -DSHADE=... says otherwise. `glint bench` compiles it once per scene:
 *   spheres  -DSLICES=32 -DSTACKS=16            (25 * 32 * 16 * 2 = 25,600 triangles)
 *   fine     -DSLICES=128 -DSTACKS=64           (409,600 triangles)
 *   flat     -DSHADE=GL_FLAT
 *   lights8  -DLIGHTS=8                         (seven of them positional, attenuated)
 *   phong    -DSHADE=GL_PHONG_WIN               (per-pixel lighting; plain Mesa rejects the
 *                                                enum and stays Gouraud)
 * It redraws forever; glint's GLUT stops after --frames frames. */
#include <math.h>
#include <GL/glut.h>

#ifndef GL_PHONG_WIN
#define GL_PHONG_WIN 0x80EA
#endif
#ifndef SLICES
#define SLICES 32
#endif
#ifndef STACKS
#define STACKS 16
#endif
#ifndef SHADE
#define SHADE GL_SMOOTH
#endif
#ifndef LIGHTS
#define LIGHTS 1
#endif

static int frame = 0;

static void sphere(float r)
{
    int i, j;
    for (i = 0; i < STACKS; i++) {
        float lat0 = M_PI * (-0.5f + (float)i / STACKS);
        float lat1 = M_PI * (-0.5f + (float)(i + 1) / STACKS);
        float z0 = sinf(lat0), r0 = cosf(lat0);
        float z1 = sinf(lat1), r1 = cosf(lat1);
        glBegin(GL_QUAD_STRIP);
        for (j = 0; j <= SLICES; j++) {
            float lng = 2.0f * M_PI * (float)j / SLICES;
            float x = cosf(lng), y = sinf(lng);
            glNormal3f(x * r1, y * r1, z1);
            glVertex3f(r * x * r1, r * y * r1, r * z1);
            glNormal3f(x * r0, y * r0, z0);
            glVertex3f(r * x * r0, r * y * r0, r * z0);
        }
        glEnd();
    }
}

static void lights(void)
{
    GLfloat sun[] = {1.0f, 1.0f, 1.0f, 0.0f};
    GLfloat white[] = {0.8f, 0.8f, 0.8f, 1.0f};
    int i;
    glLightfv(GL_LIGHT0, GL_POSITION, sun);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    glEnable(GL_LIGHT0);
    for (i = 1; i < LIGHTS; i++) {
        float a = 2.0f * M_PI * i / 7.0f;
        GLfloat pos[] = {4.0f * cosf(a), 4.0f * sinf(a), 2.0f, 1.0f};
        GLfloat colour[] = {0.2f + 0.1f * (i % 3), 0.15f * (i % 4), 0.3f, 1.0f};
        glLightfv(GL_LIGHT0 + i, GL_POSITION, pos);
        glLightfv(GL_LIGHT0 + i, GL_DIFFUSE, colour);
        glLightfv(GL_LIGHT0 + i, GL_SPECULAR, colour);
        glLightf(GL_LIGHT0 + i, GL_CONSTANT_ATTENUATION, 1.0f);
        glLightf(GL_LIGHT0 + i, GL_LINEAR_ATTENUATION, 0.1f);
        glLightf(GL_LIGHT0 + i, GL_QUADRATIC_ATTENUATION, 0.02f);
        glEnable(GL_LIGHT0 + i);
    }
}

static void display(void)
{
    GLfloat spec[] = {0.6f, 0.6f, 0.6f, 1.0f};
    int row, col;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -13.5f);
    lights();
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0f);
    for (row = 0; row < 5; row++) {
        for (col = 0; col < 5; col++) {
            GLfloat colour[] = {0.2f + 0.15f * col, 0.3f + 0.1f * row, 0.9f - 0.15f * col, 1.0f};
            glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, colour);
            glPushMatrix();
            glTranslatef(2.1f * (col - 2), 2.1f * (row - 2), 0.0f);
            glRotatef(3.0f * frame + 10.0f * (row * 5 + col), 0.3f, 1.0f, 0.2f);
            sphere(0.95f);
            glPopMatrix();
        }
    }
    glutSwapBuffers();
    frame++;
    glutPostRedisplay();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, (double)w / h, 1.0, 30.0);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(640, 480);
    glutCreateWindow("spheres");
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glShadeModel(SHADE);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
