/* fill: 1280x960, 20 near-full-screen quads with a colour per corner (GL_SMOOTH), drawn back
 * to front with the depth test on, so every quad passes it and every pixel is written 20 times:
 * a test of fill rate alone (80 triangles a frame). With -DTEXTURED (`glint bench`'s texfill)
 * each quad is also textured with a 256x256 RGBA image, GL_LINEAR, GL_MODULATE, repeated twice
 * across it. It redraws forever; glint's GLUT stops after --frames frames. */
#include <GL/glut.h>

#ifdef TEXTURED
#define TEXCOORD(s, t) glTexCoord2f(s, t)
#else
#define TEXCOORD(s, t) ((void)(s), (void)(t))
#endif

static int frame = 0;

static void display(void)
{
    int i;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (i = 0; i < 20; i++) {
        float z = 0.9f - 0.09f * i;           /* back to front: each quad is nearer */
        float s = 0.97f - 0.002f * ((i + frame) % 7);
        float t = 0.05f * i;
        float shift = 0.01f * i;              /* each quad's texels land elsewhere */
        glBegin(GL_QUADS);
        glColor3f(1.0f - t, t, 0.5f);
        TEXCOORD(shift, shift);
        glVertex3f(-s, -s, z);
        glColor3f(t, 1.0f - t, 0.2f);
        TEXCOORD(2.0f + shift, shift);
        glVertex3f(s, -s, z);
        glColor3f(0.3f, t, 1.0f - t);
        TEXCOORD(2.0f + shift, 2.0f + shift);
        glVertex3f(s, s, z);
        glColor3f(0.9f, 0.9f - t, t);
        TEXCOORD(shift, 2.0f + shift);
        glVertex3f(-s, s, z);
        glEnd();
    }
    glutSwapBuffers();
    frame++;
    glutPostRedisplay();
}

#ifdef TEXTURED
/* Rings over a diagonal gradient, with an alpha ramp: every channel varies between texels. */
static void texture(void)
{
    static GLubyte image[256][256][4];
    int i, j;
    for (i = 0; i < 256; i++) {
        for (j = 0; j < 256; j++) {
            int dx = j - 128, dy = i - 128;
            int ring = ((dx * dx + dy * dy) / 256) % 2;
            image[i][j][0] = (GLubyte)(ring ? 255 - i / 2 : 60 + j / 2);
            image[i][j][1] = (GLubyte)((i + j) / 2);
            image[i][j][2] = (GLubyte)(ring ? 40 : 255 - j);
            image[i][j][3] = (GLubyte)(128 + i / 2);
        }
    }
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 256, 256, 0, GL_RGBA, GL_UNSIGNED_BYTE, image);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_2D);
}
#endif

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(1280, 960);
    glutCreateWindow("fill");
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glShadeModel(GL_SMOOTH);
#ifdef TEXTURED
    texture();
#endif
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
