/* tex_anisotropic: GL_EXT_texture_filter_anisotropic as softpipe filters it (an elliptical
 * weighted average of the texels of the level the footprint's minor axis selects). A floor of a
 * fine checkerboard with coloured stripes recedes to the horizon in four strips, each with
 * GL_LINEAR_MIPMAP_LINEAR and GL_TEXTURE_MAX_ANISOTROPY_EXT 1, 2, 4 and 16 (16 is
 * GL_MAX_TEXTURE_MAX_ANISOTROPY_EXT on softpipe; 1 filters as without the extension); a fifth
 * asks for 64, which the texture keeps as 16; a sixth strip uses GL_LINEAR_MIPMAP_NEAREST with
 * 16, which softpipe filters without anisotropy. A wall turned about its vertical axis shows
 * the anisotropy across s rather than t. */
#include <GL/glut.h>

#ifndef GL_TEXTURE_MAX_ANISOTROPY_EXT
#define GL_TEXTURE_MAX_ANISOTROPY_EXT 0x84FE
#endif

#define SIZE 128
static GLubyte texels[SIZE * SIZE * 3];
static GLuint name;

static void make_texture(void)
{
    int x, y;
    for (y = 0; y < SIZE; y++)
        for (x = 0; x < SIZE; x++) {
            GLubyte *t = texels + 3 * (y * SIZE + x);
            int on = ((x / 8) + (y / 8)) % 2;
            t[0] = on ? 230 : 30;
            t[1] = on ? 230 : 30;
            t[2] = on ? 230 : 30;
            if (x % 32 < 3)
                t[0] = 250, t[1] = 40, t[2] = 40;
            if (y % 32 < 3)
                t[0] = 40, t[1] = 80, t[2] = 250;
        }
    glGenTextures(1, &name);
    glBindTexture(GL_TEXTURE_2D, name);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, SIZE, SIZE, 0, GL_RGB, GL_UNSIGNED_BYTE, texels);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
}

static void strip(float x0, float x1, GLenum min_filter, float anisotropy)
{
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, min_filter);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY_EXT, anisotropy);
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0); glVertex3f(x0, -1.0f, -1.2f);
    glTexCoord2f(1, 0); glVertex3f(x1, -1.0f, -1.2f);
    glTexCoord2f(1, 16); glVertex3f(x1, -1.0f, -60.0f);
    glTexCoord2f(0, 16); glVertex3f(x0, -1.0f, -60.0f);
    glEnd();
}

static void display(void)
{
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(50.0, 1.5, 0.5, 100.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    strip(-1.5f, -1.0f, GL_LINEAR_MIPMAP_LINEAR, 1.0f);
    strip(-1.0f, -0.5f, GL_LINEAR_MIPMAP_LINEAR, 2.0f);
    strip(-0.5f, 0.0f, GL_LINEAR_MIPMAP_LINEAR, 4.0f);
    strip(0.0f, 0.5f, GL_LINEAR_MIPMAP_LINEAR, 16.0f);
    strip(0.5f, 1.0f, GL_LINEAR_MIPMAP_LINEAR, 64.0f);
    strip(1.0f, 1.5f, GL_LINEAR_MIPMAP_NEAREST, 16.0f);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY_EXT, 8.0f);
    glPushMatrix();
    glTranslatef(0.0f, 0.6f, -3.0f);
    glRotatef(80.0f, 0.0f, 1.0f, 0.0f);
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0); glVertex3f(-4.0f, -0.4f, 0.0f);
    glTexCoord2f(8, 0); glVertex3f(4.0f, -0.4f, 0.0f);
    glTexCoord2f(8, 1); glVertex3f(4.0f, 0.4f, 0.0f);
    glTexCoord2f(0, 1); glVertex3f(-4.0f, 0.4f, 0.0f);
    glEnd();
    glPopMatrix();
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
    glutInitWindowSize(300, 200);
    glutCreateWindow("tex_anisotropic");
    make_texture();
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
