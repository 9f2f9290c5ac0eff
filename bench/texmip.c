/* texmip: a floor receding to the horizon and 25 spheres standing on it in a 5x5 grid, all lit
 * (one directional light) and textured with one mipmapped image (gluBuild2DMipmaps,
 * GL_LINEAR_MIPMAP_LINEAR, GL_MODULATE), 640x480. The floor repeats the texture every two
 * units out to 120 units away, so its quads take every level; the spheres are gluSpheres of
 * 32x16 with gluQuadricTexture, turning a little each frame (25 * 32 * 16 * 2 = 25,600
 * triangles). It redraws forever; glint's GLUT stops after --frames frames. */
#include <GL/glut.h>

static int frame = 0;
static GLUquadric *quadric;

/* Bricks: mortar lines and a shade per brick, so that every level of the pyramid differs. */
static void texture(void)
{
    static GLubyte image[256][256][3];
    int i, j;
    for (i = 0; i < 256; i++) {
        for (j = 0; j < 256; j++) {
            int row = i / 16, shifted = j + (row % 2) * 16;
            int mortar = i % 16 < 2 || shifted % 32 < 2;
            int shade = (row * 7 + shifted / 32 * 13) % 5;
            image[i][j][0] = (GLubyte)(mortar ? 200 : 150 + 20 * shade);
            image[i][j][1] = (GLubyte)(mortar ? 200 : 60 + 10 * shade);
            image[i][j][2] = (GLubyte)(mortar ? 190 : 40 + (j % 7) * 4);
        }
    }
    gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGB, 256, 256, GL_RGB, GL_UNSIGNED_BYTE, image);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_2D);
}

static void floor_quad(void)
{
    GLfloat white[] = {0.9f, 0.9f, 0.9f, 1.0f};
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, white);
    glBegin(GL_QUADS);
    glNormal3f(0.0f, 1.0f, 0.0f);
    glTexCoord2f(-20.0f, 5.0f);
    glVertex3f(-40.0f, -1.0f, 10.0f);
    glTexCoord2f(20.0f, 5.0f);
    glVertex3f(40.0f, -1.0f, 10.0f);
    glTexCoord2f(20.0f, -60.0f);
    glVertex3f(40.0f, -1.0f, -120.0f);
    glTexCoord2f(-20.0f, -60.0f);
    glVertex3f(-40.0f, -1.0f, -120.0f);
    glEnd();
}

static void display(void)
{
    GLfloat sun[] = {0.4f, 1.0f, 0.6f, 0.0f};
    int row, col;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    gluLookAt(0.0, 4.0, 7.0, 0.0, 0.0, -5.0, 0.0, 1.0, 0.0);
    glLightfv(GL_LIGHT0, GL_POSITION, sun);
    floor_quad();
    for (row = 0; row < 5; row++) {
        for (col = 0; col < 5; col++) {
            GLfloat colour[] = {0.5f + 0.1f * col, 0.6f + 0.08f * row, 1.0f - 0.1f * col, 1.0f};
            glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, colour);
            glPushMatrix();
            glTranslatef(2.4f * (col - 2), 0.0f, -2.6f * row);
            glRotatef(3.0f * frame + 10.0f * (row * 5 + col), 0.3f, 1.0f, 0.2f);
            gluSphere(quadric, 0.95, 32, 16);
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
    gluPerspective(45.0, (double)w / h, 0.5, 150.0);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv)
{
    GLfloat white[] = {0.8f, 0.8f, 0.8f, 1.0f};
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(640, 480);
    glutCreateWindow("texmip");
    glClearColor(0.5f, 0.6f, 0.8f, 1.0f);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glEnable(GL_LIGHT0);
    glShadeModel(GL_SMOOTH);
    quadric = gluNewQuadric();
    gluQuadricTexture(quadric, GL_TRUE);
    texture();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
