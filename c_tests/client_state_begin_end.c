/* client_state_begin_end: issue 26's client-state behaviours, in text mode
 * (client_state_begin_end.expected, softpipe's output):
 * - glEnable/glDisable/glIsEnabled of the client array names act as
 *   glEnableClientState does (Mesa's compatibility contexts), also from a list;
 * - the client-state calls between glBegin and glEnd (gl*Pointer,
 *   glInterleavedArrays, gl{Enable,Disable}ClientState, gl{Push,Pop}ClientAttrib,
 *   glDrawArrays, glDrawElements) record GL_INVALID_OPERATION;
 * - a list's glBegin/glEnd (or the glDrawArrays it compiled), called between
 *   glBegin and glEnd, records GL_INVALID_OPERATION and draws nothing, while
 *   the caller's primitive goes on.
 * What is drawn is read back with glReadPixels. */
#include <GL/glut.h>
#include <stdio.h>
#include <stdlib.h>

static int line_number;

static void report(const char *what)
{
    printf("%3d %-62s 0x%04X\n", ++line_number, what, glGetError());
}

#define CHECK(call) do { call; report(#call); } while (0)
#define INSIDE(call) do { glBegin(GL_POINTS); call; glEnd(); report("inside: " #call); } while (0)

static const GLfloat square[8] = {-0.5f, -0.5f, 0.5f, -0.5f, 0.5f, 0.5f, -0.5f, 0.5f};
static const GLubyte colors[16] = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 0, 255};
static const GLubyte indices[4] = {0, 1, 2, 3};

/* How many of the 32x32 pixels are not black. */
static int drawn(void)
{
    static GLubyte pixels[32 * 32 * 4];
    int i, n = 0;
    glReadPixels(0, 0, 32, 32, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    for (i = 0; i < 32 * 32; i++)
        n += (pixels[4 * i] | pixels[4 * i + 1] | pixels[4 * i + 2]) != 0;
    glClear(GL_COLOR_BUFFER_BIT);
    return n;
}

static void state(const char *what)
{
    GLboolean b[6];
    glGetBooleanv(GL_VERTEX_ARRAY, &b[0]);
    glGetBooleanv(GL_COLOR_ARRAY, &b[1]);
    glGetBooleanv(GL_NORMAL_ARRAY, &b[2]);
    glGetBooleanv(GL_TEXTURE_COORD_ARRAY, &b[3]);
    glGetBooleanv(GL_EDGE_FLAG_ARRAY, &b[4]);
    glGetBooleanv(GL_INDEX_ARRAY, &b[5]);
    printf("    %-30s vertex %d color %d normal %d texcoord %d edge %d index %d isenabled(vertex) %d (error 0x%04X)\n", what,
           b[0], b[1], b[2], b[3], b[4], b[5], glIsEnabled(GL_VERTEX_ARRAY), glGetError());
}

static void display(void)
{
    static GLfloat interleaved[4 * 5];
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glVertexPointer(2, GL_FLOAT, 0, square);
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, colors);

    /* glEnable of client arrays. */
    CHECK(glEnable(GL_VERTEX_ARRAY));
    CHECK(glEnable(GL_COLOR_ARRAY));
    state("enabled by glEnable");
    CHECK(glDrawArrays(GL_QUADS, 0, 4));
    printf("    drawn %d\n", drawn());
    CHECK(glDisable(GL_COLOR_ARRAY));
    CHECK(glEnable(GL_NORMAL_ARRAY));
    CHECK(glEnable(GL_TEXTURE_COORD_ARRAY));
    CHECK(glEnable(GL_EDGE_FLAG_ARRAY));
    CHECK(glEnable(GL_INDEX_ARRAY));
    state("more");
    CHECK(glDisable(GL_NORMAL_ARRAY));
    CHECK(glDisable(GL_TEXTURE_COORD_ARRAY));
    CHECK(glDisable(GL_EDGE_FLAG_ARRAY));
    CHECK(glDisable(GL_INDEX_ARRAY));
    CHECK(glDisable(GL_VERTEX_ARRAY));
    state("disabled by glDisable");
    /* From a list: glEnable is recorded, glEnableClientState is not. */
    glNewList(1, GL_COMPILE);
    glEnable(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glEndList();
    report("after compiling list 1");
    state("after compiling list 1");
    glCallList(1);
    state("after calling list 1");
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
    /* glPushClientAttrib saves what glEnable set. */
    glEnable(GL_VERTEX_ARRAY);
    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
    glDisable(GL_VERTEX_ARRAY);
    glPopClientAttrib();
    state("after push, disable, pop");
    glDisable(GL_VERTEX_ARRAY);

    /* Client-state calls between glBegin and glEnd. */
    INSIDE(glVertexPointer(2, GL_FLOAT, 0, square));
    INSIDE(glColorPointer(4, GL_UNSIGNED_BYTE, 0, colors));
    INSIDE(glNormalPointer(GL_FLOAT, 0, square));
    INSIDE(glTexCoordPointer(2, GL_FLOAT, 0, square));
    INSIDE(glEdgeFlagPointer(0, colors));
    INSIDE(glIndexPointer(GL_FLOAT, 0, square));
    INSIDE(glInterleavedArrays(GL_C3F_V3F, 0, interleaved));
    INSIDE(glEnableClientState(GL_VERTEX_ARRAY));
    INSIDE(glDisableClientState(GL_VERTEX_ARRAY));
    INSIDE(glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS));
    INSIDE(glPopClientAttrib());
    INSIDE(glEnable(GL_VERTEX_ARRAY));
    state("after the calls inside");
    glEnableClientState(GL_VERTEX_ARRAY);
    INSIDE(glDrawArrays(GL_QUADS, 0, 4));
    INSIDE(glDrawElements(GL_QUADS, 4, GL_UNSIGNED_BYTE, indices));
    INSIDE(glArrayElement(0));
    printf("    drawn %d\n", drawn());

    /* A list's primitive called inside glBegin/glEnd. */
    glEnableClientState(GL_COLOR_ARRAY);
    glNewList(2, GL_COMPILE);
    glDrawArrays(GL_QUADS, 0, 4);
    glEndList();
    glNewList(3, GL_COMPILE);
    glColor3f(1, 1, 1);
    glBegin(GL_TRIANGLES);
    glVertex2f(-1, -1); glVertex2f(0, -1); glVertex2f(0, 0);
    glEnd();
    glEndList();
    glNewList(4, GL_COMPILE);
    glVertex2f(1, 1);
    glEndList();
    report("after compiling lists 2-4");
    glCallList(2);
    printf("    list 2 outside: drawn %d (error 0x%04X)\n", drawn(), glGetError());
    glCallList(3);
    printf("    list 3 outside: drawn %d (error 0x%04X)\n", drawn(), glGetError());
    /* Inside a triangle: lists 2 and 3 add nothing; list 4's vertex completes it. */
    glColor3f(0, 1, 0);
    glBegin(GL_TRIANGLES);
    glVertex2f(-1, 1);
    glCallList(2);
    glVertex2f(1, -1);
    glCallList(3);
    glCallList(4);
    glEnd();
    report("triangle with lists 2, 3 and 4 inside");
    printf("    drawn %d\n", drawn());
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
    fflush(stdout);
    exit(0);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGBA);
    glutInitWindowSize(32, 32);
    glutCreateWindow("client state");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
