/* tex_multi_lists_attribs: texture units set up inside display lists and put back by the
 * attribute stacks, as an image. A list selects unit 1 (glActiveTexture), binds, enables and
 * sets its environment and texture matrix, and gives glMultiTexCoord per vertex; calling it
 * draws a quad with both units. glPushAttrib(GL_TEXTURE_BIT | GL_ENABLE_BIT) around a change
 * of unit 1's binding, environment and enable (and of the active unit) must bring all of it
 * back, as must glPushAttrib(GL_TEXTURE_BIT) alone for unit 2's texgen and binding, and
 * glPushAttrib(GL_ENABLE_BIT) alone for enables set on units 1 and 2; glPushClientAttrib
 * restores unit 1's coordinate array and the client-active unit. Each quad is drawn after a
 * pop, so a unit left changed shows. */
#define GL_GLEXT_PROTOTYPES
#include <GL/glut.h>
#include <GL/glext.h>

static GLubyte checker[8][8][3], stripes[8][8][3], dots[8][8];
static GLuint names[3], setup_list, quad_list;

static void make_images(void)
{
    int i, j;
    for (i = 0; i < 8; i++)
        for (j = 0; j < 8; j++) {
            int c = (i + j) % 2;
            checker[i][j][0] = (GLubyte)(c ? 255 : 60);
            checker[i][j][1] = (GLubyte)(c ? 230 : 90);
            checker[i][j][2] = (GLubyte)(c ? 120 : 200);
            stripes[i][j][0] = (GLubyte)(j % 4 < 2 ? 250 : 20);
            stripes[i][j][1] = (GLubyte)(128);
            stripes[i][j][2] = (GLubyte)(i * 32);
            dots[i][j] = (GLubyte)((i % 3 == 0 && j % 3 == 0) ? 255 : 100);
        }
}

static void texture(GLuint name, GLint internal, GLenum format, const void *pixels)
{
    glBindTexture(GL_TEXTURE_2D, name);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, internal, 8, 8, 0, format, GL_UNSIGNED_BYTE, pixels);
}

static void init(void)
{
    make_images();
    glGenTextures(3, names);
    texture(names[0], GL_RGB, GL_RGB, checker);
    texture(names[1], GL_RGB, GL_RGB, stripes);
    texture(names[2], GL_LUMINANCE, GL_LUMINANCE, dots);
    glBindTexture(GL_TEXTURE_2D, names[0]);
    glEnable(GL_TEXTURE_2D);
    setup_list = glGenLists(2);
    quad_list = setup_list + 1;
    glNewList(setup_list, GL_COMPILE);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, names[1]);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_ADD);
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glScalef(2.0f, 1.0f, 1.0f);
    glMatrixMode(GL_MODELVIEW);
    glActiveTexture(GL_TEXTURE0);
    glEndList();
    glNewList(quad_list, GL_COMPILE);
    glBegin(GL_QUADS);
    glColor3f(0.6f, 0.6f, 0.6f);
    glMultiTexCoord2f(GL_TEXTURE0, 0, 0); glMultiTexCoord2f(GL_TEXTURE1, 0, 0); glMultiTexCoord2f(GL_TEXTURE2, 0, 0); glVertex2f(0, 0);
    glMultiTexCoord2f(GL_TEXTURE0, 1, 0); glMultiTexCoord2f(GL_TEXTURE1, 1, 0); glMultiTexCoord2f(GL_TEXTURE2, 1, 0); glVertex2f(0.9f, 0);
    glMultiTexCoord2f(GL_TEXTURE0, 1, 1); glMultiTexCoord2f(GL_TEXTURE1, 1, 1); glMultiTexCoord2f(GL_TEXTURE2, 1, 1); glVertex2f(0.9f, 0.9f);
    glMultiTexCoord2f(GL_TEXTURE0, 0, 1); glMultiTexCoord2f(GL_TEXTURE1, 0, 1); glMultiTexCoord2f(GL_TEXTURE2, 0, 1); glVertex2f(0, 0.9f);
    glEnd();
    glEndList();
}

static void at(float x, float y)
{
    glPushMatrix();
    glTranslatef(x, y, 0.0f);
    glCallList(quad_list);
    glPopMatrix();
}

static void display(void)
{
    GLfloat coords[8] = { 0, 0, 3, 0, 3, 3, 0, 3 };
    GLfloat positions[8] = { 0, 0, 0.9f, 0, 0.9f, 0.9f, 0, 0.9f };
    GLfloat plane[4] = { 4.0f, 0.0f, 0.0f, 0.0f };
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0.0, 4.0, 0.0, 3.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    at(0.05f, 2.05f);                 /* unit 0 alone */
    glCallList(setup_list);
    at(1.05f, 2.05f);                 /* units 0 and 1 from the list */
    glPushAttrib(GL_TEXTURE_BIT | GL_ENABLE_BIT);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, names[2]);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    at(2.05f, 2.05f);                 /* unit 1 changed (the active unit is 1 now) */
    glDisable(GL_TEXTURE_2D);
    glActiveTexture(GL_TEXTURE0);
    glDisable(GL_TEXTURE_2D);
    glPopAttrib();
    at(3.05f, 2.05f);                 /* as after the list again */
    /* GL_TEXTURE_BIT alone: unit 2's binding and texgen. */
    glPushAttrib(GL_TEXTURE_BIT);
    glActiveTexture(GL_TEXTURE2);
    glBindTexture(GL_TEXTURE_2D, names[2]);
    glEnable(GL_TEXTURE_2D);
    glEnable(GL_TEXTURE_GEN_S);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glTexGenfv(GL_S, GL_OBJECT_PLANE, plane);
    at(0.05f, 1.05f);                 /* three units, unit 2 generating s */
    glPopAttrib();
    at(1.05f, 1.05f);                 /* unit 2's binding and enables back: two units */
    /* GL_ENABLE_BIT alone: the enables of units 1 and 2. */
    glPushAttrib(GL_ENABLE_BIT);
    glActiveTexture(GL_TEXTURE1);
    glDisable(GL_TEXTURE_2D);
    glActiveTexture(GL_TEXTURE2);
    glEnable(GL_TEXTURE_2D);
    at(2.05f, 1.05f);                 /* units 0 and 2 (unit 2 bound to texture 0 of the default) */
    glPopAttrib();
    glActiveTexture(GL_TEXTURE0);
    at(3.05f, 1.05f);
    /* glPushClientAttrib: unit 1's coordinate array and the client-active unit. */
    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
    glClientActiveTexture(GL_TEXTURE1);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glTexCoordPointer(2, GL_FLOAT, 0, coords);
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, positions);
    glPushMatrix();
    glTranslatef(0.05f, 0.05f, 0.0f);
    glDrawArrays(GL_QUADS, 0, 4);     /* unit 1's coordinates from the array */
    glPopMatrix();
    glPopClientAttrib();
    glPushMatrix();
    glTranslatef(1.05f, 0.05f, 0.0f);
    glTexCoordPointer(2, GL_FLOAT, 0, coords);   /* unit 0's array now, left disabled */
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, positions);
    glMultiTexCoord2f(GL_TEXTURE1, 0.5f, 0.5f);
    glDrawArrays(GL_QUADS, 0, 4);     /* unit 1 at the current coordinates: one texel */
    glDisableClientState(GL_VERTEX_ARRAY);
    glPopMatrix();
    glFlush();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
    glutInitWindowSize(320, 240);
    glutCreateWindow("tex_multi_lists_attribs");
    init();
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
