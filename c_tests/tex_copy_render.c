/* tex_copy_render: render to texture, as a course's "copy the framebuffer" exercise does it.
 * A lit teapot is drawn into a 128x128 corner of the back buffer and copied into a texture with
 * glCopyTexImage2D; a smooth-coloured triangle is drawn there next and copied over the middle of
 * the texture with glCopyTexSubImage2D; a row of the framebuffer becomes a 1D texture with
 * glCopyTexImage1D (with a border) and a part of it is replaced with glCopyTexSubImage1D. Then
 * the buffer is cleared and the textures are drawn: the 2D one on a quad turned in perspective
 * (GL_LINEAR) and on a small one under GL_MODULATE, the 1D one on a strip; last, the textured
 * scene itself is copied (from a display list) and drawn once more, smaller, in a corner. */
#include <GL/glut.h>

static GLuint names[3];
static GLuint copy_list;

static void textured_quad(float x0, float y0, float x1, float y1)
{
    glBegin(GL_QUADS);
    glTexCoord2f(0.0f, 0.0f); glVertex2f(x0, y0);
    glTexCoord2f(1.0f, 0.0f); glVertex2f(x1, y0);
    glTexCoord2f(1.0f, 1.0f); glVertex2f(x1, y1);
    glTexCoord2f(0.0f, 1.0f); glVertex2f(x0, y1);
    glEnd();
}

static void init(void)
{
    static const GLfloat light_position[] = { 1.0f, 1.0f, 1.0f, 0.0f };
    int i;
    glGenTextures(3, names);
    for (i = 0; i < 3; i++) {
        GLenum target = i == 1 ? GL_TEXTURE_1D : GL_TEXTURE_2D;
        glBindTexture(target, names[i]);
        glTexParameteri(target, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        glTexParameteri(target, GL_TEXTURE_MAG_FILTER, i == 1 ? GL_NEAREST : GL_LINEAR);
        glTexParameteri(target, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glTexParameteri(target, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    }
    glLightfv(GL_LIGHT0, GL_POSITION, light_position);
    glEnable(GL_LIGHT0);
    copy_list = glGenLists(1);
    glNewList(copy_list, GL_COMPILE);
    glBindTexture(GL_TEXTURE_2D, names[2]);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 0, 0, 256, 256, 0);
    glEndList();
}

static void draw_sources(void)
{
    glViewport(0, 0, 128, 128);
    glClearColor(0.1f, 0.2f, 0.3f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.5, 1.5, -1.5, 1.5, -3.0, 3.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glRotatef(30.0f, 1.0f, 1.0f, 0.0f);
    glutSolidTeapot(0.9);
    glDisable(GL_LIGHTING);
    glDisable(GL_DEPTH_TEST);
    glBindTexture(GL_TEXTURE_2D, names[0]);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 0, 0, 128, 128, 0);

    glLoadIdentity();
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 0.0f, 0.0f); glVertex2f(-1.5f, -1.5f);
    glColor3f(0.0f, 1.0f, 0.0f); glVertex2f(1.5f, -1.5f);
    glColor3f(0.0f, 0.0f, 1.0f); glVertex2f(0.0f, 1.5f);
    glEnd();
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 32, 32, 32, 16, 64, 64);

    glBindTexture(GL_TEXTURE_1D, names[1]);
    glCopyTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 0, 40, 66, 1);
    glCopyTexSubImage1D(GL_TEXTURE_1D, 0, 40, 60, 100, 16);
}

static void display(void)
{
    draw_sources();
    glViewport(0, 0, 256, 256);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(50.0, 1.0, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -3.2f);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    glBindTexture(GL_TEXTURE_2D, names[0]);
    glPushMatrix();
    glTranslatef(-0.3f, 0.3f, 0.0f);
    glRotatef(35.0f, 0.0f, 1.0f, 0.0f);
    glRotatef(-20.0f, 1.0f, 0.0f, 0.0f);
    textured_quad(-0.8f, -0.8f, 0.8f, 0.8f);
    glPopMatrix();
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glColor3f(1.0f, 0.8f, 0.3f);
    textured_quad(0.75f, 0.55f, 1.25f, 1.05f);
    glDisable(GL_TEXTURE_2D);

    glEnable(GL_TEXTURE_1D);
    glColor3f(1.0f, 1.0f, 1.0f);
    glBegin(GL_QUADS);
    glTexCoord1f(0.0f); glVertex2f(-1.2f, -1.25f);
    glTexCoord1f(1.0f); glVertex2f(0.6f, -1.25f);
    glTexCoord1f(1.0f); glVertex2f(0.6f, -1.05f);
    glTexCoord1f(0.0f); glVertex2f(-1.2f, -1.05f);
    glEnd();
    glDisable(GL_TEXTURE_1D);

    glCallList(copy_list);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 256.0, 0.0, 256.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    textured_quad(176.0f, 8.0f, 248.0f, 80.0f);
    glDisable(GL_TEXTURE_2D);
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(256, 256);
    glutCreateWindow("tex_copy_render");
    init();
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
