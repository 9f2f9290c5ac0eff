/* tex_3d_list: 3D texture calls compiled into display lists keep the image as it was
 * unpacked at compile time (GL 1.4 section 5.4): glTexImage3D, glTexSubImage3D and
 * glCopyTexSubImage3D in GL_COMPILE lists, the client volume overwritten after compiling and
 * the unpack state changed (GL_UNPACK_SKIP_IMAGES, GL_UNPACK_ROW_LENGTH), then the lists
 * called; a GL_COMPILE_AND_EXECUTE list of glTexParameteri and glTexImage3D of another
 * object; glBindTexture of a 3D name and glEnable(GL_TEXTURE_3D) in a list. Quads show slices
 * of each volume (GL_NEAREST), and a cube textured by its object coordinates (texgen). */
#define GL_GLEXT_PROTOTYPES
#include <GL/glut.h>
#include <GL/glext.h>

#define N 8
static GLubyte volume[2 * N][N][N][4];
static GLubyte patch[3][4][4][4];
static GLuint lists;

static void fill_volume(int shift)
{
    int x, y, z;
    for (z = 0; z < 2 * N; z++)
        for (y = 0; y < N; y++)
            for (x = 0; x < N; x++) {
                GLubyte *t = volume[z][y][x];
                t[0] = (GLubyte)((x * 32 + shift) & 255);
                t[1] = (GLubyte)((y * 32 + shift * 2) & 255);
                t[2] = (GLubyte)(z * 16);
                t[3] = 255;
            }
}

static void fill_patch(GLubyte r, GLubyte g, GLubyte b)
{
    int i;
    for (i = 0; i < 3 * 4 * 4; i++) {
        GLubyte *t = patch[0][0][i];
        t[0] = (GLubyte)(i % 2 ? r : r / 2);
        t[1] = g;
        t[2] = b;
        t[3] = 255;
    }
}

static void init(void)
{
    lists = glGenLists(4);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    fill_volume(0);
    fill_patch(250, 240, 40);

    glBindTexture(GL_TEXTURE_3D, 1);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glNewList(lists, GL_COMPILE);
    glBindTexture(GL_TEXTURE_3D, 1);
    /* The second half of the volume: 8 images skipped. */
    glPixelStorei(GL_UNPACK_SKIP_IMAGES, N);
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, N, N, N, 0, GL_RGBA, GL_UNSIGNED_BYTE, volume);
    glPixelStorei(GL_UNPACK_SKIP_IMAGES, 0);
    glTexSubImage3D(GL_TEXTURE_3D, 0, 2, 3, 1, 4, 4, 3, GL_RGBA, GL_UNSIGNED_BYTE, patch);
    glEndList();

    glNewList(lists + 1, GL_COMPILE);
    glBindTexture(GL_TEXTURE_3D, 1);
    glCopyTexSubImage3D(GL_TEXTURE_3D, 0, 1, 2, 6, 10, 5, 5, 3);
    glEnable(GL_TEXTURE_3D);
    glEndList();

    /* What the lists hold must not change with the client's memory or unpack state. */
    fill_volume(100);
    fill_patch(20, 30, 250);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 3);

    glNewList(lists + 2, GL_COMPILE_AND_EXECUTE);
    glBindTexture(GL_TEXTURE_3D, 2);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGB, N, N, 2 * N, 0, GL_RGBA, GL_UNSIGNED_BYTE, volume);
    glEndList();
    fill_volume(200);
}

static void slice(float x, float y, float size, float r)
{
    glBegin(GL_QUADS);
    glTexCoord3f(0, 0, r); glVertex2f(x, y);
    glTexCoord3f(1, 0, r); glVertex2f(x + size, y);
    glTexCoord3f(1, 1, r); glVertex2f(x + size, y + size);
    glTexCoord3f(0, 1, r); glVertex2f(x, y + size);
    glEnd();
}

static void textured_cube(void)
{
    static const GLfloat s_plane[4] = { 0.5f, 0, 0, 0.5f }, t_plane[4] = { 0, 0.5f, 0, 0.5f }, r_plane[4] = { 0, 0, 0.5f, 0.5f };
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glTexGenfv(GL_S, GL_OBJECT_PLANE, s_plane);
    glTexGenfv(GL_T, GL_OBJECT_PLANE, t_plane);
    glTexGenfv(GL_R, GL_OBJECT_PLANE, r_plane);
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);
    glEnable(GL_TEXTURE_GEN_R);
    glEnable(GL_DEPTH_TEST);
    glPushMatrix();
    glTranslatef(190, 64, 0);
    glRotatef(35, 1, 0, 0);
    glRotatef(-40, 0, 1, 0);
    glScalef(45, 45, 45);
    glutSolidCube(1.9);
    glPopMatrix();
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_TEXTURE_GEN_S);
    glDisable(GL_TEXTURE_GEN_T);
    glDisable(GL_TEXTURE_GEN_R);
}

static void display(void)
{
    int i;
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 256, 0, 256, -200, 200);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    /* The framebuffer's rectangle that glCopyTexSubImage3D reads, drawn first. */
    glColor3ub(230, 60, 200);
    glRecti(10, 5, 15, 8);
    glColor3ub(40, 220, 90);
    glRecti(11, 6, 13, 7);
    glCallList(lists);
    glCallList(lists + 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(1, 1, 1);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    for (i = 0; i < 4; i++)
        slice(4 + 63 * i, 196, 56, (2 * i + 0.5f) / N);
    glBindTexture(GL_TEXTURE_3D, 2);
    for (i = 0; i < 4; i++)
        slice(4 + 63 * i, 136, 56, (4 * i + 1.5f) / (2 * N));
    glBindTexture(GL_TEXTURE_3D, 1);
    textured_cube();
    glBindTexture(GL_TEXTURE_3D, 2);
    glPushMatrix();
    glTranslatef(-125, 0, 0);
    textured_cube();
    glPopMatrix();
    glDisable(GL_TEXTURE_3D);
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(256, 256);
    glutCreateWindow("tex_3d_list");
    init();
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
