/* list_errors: the GL errors and values of display-list and attribute-stack calls, printed one
 * per line and compared with OSMesa's (list_errors.expected was measured from OSMesa softpipe
 * with `glint run --backend osmesa`). Covers glNewList/glEndList misuse, glGenLists/
 * glDeleteLists/glIsList, errors of recorded calls raised when the list executes, calls that
 * execute at once while compiling, glCallLists' count and type errors, the nesting limit,
 * and the attribute stacks' overflow, underflow and restored values. */
#include <GL/glut.h>
#include <stdio.h>

static void check(const char *what)
{
    printf("%-44s 0x%04X\n", what, glGetError());
}

static void show_int(const char *what, GLenum pname)
{
    GLint v[16] = { -1, -1, -1, -1 };
    glGetIntegerv(pname, v);
    printf("%-44s %d\n", what, pname == GL_VIEWPORT ? v[2] : v[0]);
}

static void list_management(void)
{
    GLuint first, again;
    glEndList();                          check("glEndList without glNewList");
    glNewList(0, GL_COMPILE);             check("glNewList(0)");
    glNewList(1, 0x1234);                 check("glNewList(bad mode)");
    glNewList(0, 0x1234);                 check("glNewList(0, bad mode)");
    glNewList(1, GL_COMPILE);             check("glNewList(1)");
    printf("%-44s %d\n", "glIsList(1) while compiling it", glIsList(1));
    glNewList(2, GL_COMPILE);             check("glNewList inside glNewList");
    show_int("GL_LIST_INDEX while compiling", GL_LIST_INDEX);
    show_int("GL_LIST_MODE while compiling", GL_LIST_MODE);
    glEndList();                          check("glEndList");
    show_int("GL_LIST_INDEX after", GL_LIST_INDEX);
    printf("%-44s %d %d\n", "glIsList(1), glIsList(2)", glIsList(1), glIsList(2));

    printf("%-44s %u\n", "glGenLists(-1)", glGenLists(-1)); check("after glGenLists(-1)");
    printf("%-44s %u\n", "glGenLists(0)", glGenLists(0));   check("after glGenLists(0)");
    first = glGenLists(3);
    printf("%-44s %u\n", "glGenLists(3)", first);
    printf("%-44s %d %d %d\n", "glIsList on the three", glIsList(first), glIsList(first + 1), glIsList(first + 2));
    glDeleteLists(first, -1);             check("glDeleteLists(range -1)");
    glDeleteLists(first + 1, 2);          check("glDeleteLists(first + 1, 2)");
    printf("%-44s %d %d %d\n", "glIsList after", glIsList(first), glIsList(first + 1), glIsList(first + 2));
    again = glGenLists(2);
    printf("%-44s %d\n", "glGenLists(2) - first", (int)(again - first));
    glDeleteLists(0, 1000);               check("glDeleteLists(0, 1000)");
    printf("%-44s %d %d\n", "glIsList(1), glIsList(first)", glIsList(1), glIsList(first));
    glCallList(999);                      check("glCallList of an undefined list");
}

static void recorded_errors(void)
{
    GLfloat m[16];
    GLubyte names[2] = { 1, 2 };
    glNewList(5, GL_COMPILE);
    glEnable(0x9999);
    glMatrixMode(GL_COLOR_INDEX);
    glLineWidth(-1.0f);
    glEndList();                          check("bad calls compiled (GL_COMPILE)");
    glCallList(5);                        check("glCallList: first of their errors");
    glGetError();                         check("glGetError once more");

    glNewList(6, GL_COMPILE_AND_EXECUTE);
    glEnable(0x9999);                     check("bad glEnable under COMPILE_AND_EXECUTE");
    glEndList();
    glCallList(6);                        check("glCallList(6)");

    glCallLists(-1, GL_UNSIGNED_BYTE, names); check("glCallLists(n -1)");
    glCallLists(2, GL_DOUBLE, names);     check("glCallLists(GL_DOUBLE)");
    glCallLists(0, GL_DOUBLE, names);     check("glCallLists(0, GL_DOUBLE)");
    glNewList(7, GL_COMPILE);
    glCallLists(2, GL_DOUBLE, names);     check("glCallLists(GL_DOUBLE) compiled");
    glEndList();
    glCallList(7);                        check("glCallList(7)");

    /* calls GL executes at once while compiling */
    glNewList(8, GL_COMPILE);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 3); check("glPixelStorei(bad) while compiling");
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    show_int("GL_UNPACK_ALIGNMENT while compiling", GL_UNPACK_ALIGNMENT);
    printf("%-44s %u\n", "glGenLists(1) while compiling", glGenLists(1) > 8);
    printf("%-44s %d\n", "glIsEnabled(GL_LIGHTING) while compiling", glIsEnabled(GL_LIGHTING));
    glEnable(GL_LIGHTING);
    printf("%-44s %d\n", "  after a compiled glEnable", glIsEnabled(GL_LIGHTING));
    glLoadIdentity();
    glTranslatef(3.0f, 0.0f, 0.0f);
    glGetFloatv(GL_MODELVIEW_MATRIX, m);
    printf("%-44s %g\n", "  modelview x after a compiled translate", m[12]);
    glListBase(40);
    show_int("  GL_LIST_BASE after a compiled glListBase", GL_LIST_BASE);
    glPushAttrib(GL_ALL_ATTRIB_BITS);
    show_int("  GL_ATTRIB_STACK_DEPTH, compiled push", GL_ATTRIB_STACK_DEPTH);
    glEndList();                          check("glEndList(8)");
    glCallList(8);
    printf("%-44s %d\n", "glIsEnabled(GL_LIGHTING) after glCallList", glIsEnabled(GL_LIGHTING));
    glGetFloatv(GL_MODELVIEW_MATRIX, m);
    printf("%-44s %g\n", "  modelview x", m[12]);
    show_int("  GL_LIST_BASE", GL_LIST_BASE);
    show_int("  GL_ATTRIB_STACK_DEPTH", GL_ATTRIB_STACK_DEPTH);
    glPopAttrib();                        check("glPopAttrib");
    printf("%-44s %d\n", "glIsEnabled(GL_LIGHTING) after the pop", glIsEnabled(GL_LIGHTING));
    show_int("  GL_LIST_BASE after the pop", GL_LIST_BASE);
    glListBase(0);

    /* a list that calls itself: stops at the nesting limit */
    glNewList(9, GL_COMPILE);
    glTranslatef(1.0f, 0.0f, 0.0f);
    glCallList(9);
    glEndList();
    glLoadIdentity();
    glCallList(9);                        check("self-calling list");
    glGetFloatv(GL_MODELVIEW_MATRIX, m);
    printf("%-44s %g\n", "translations it applied", m[12]);
    show_int("GL_MAX_LIST_NESTING", GL_MAX_LIST_NESTING);
    glLoadIdentity();

    /* redefining a list replaces it; the old one stays callable until glEndList */
    glNewList(10, GL_COMPILE); glTranslatef(1.0f, 0.0f, 0.0f); glEndList();
    glNewList(10, GL_COMPILE);
    glCallList(10);
    glTranslatef(5.0f, 0.0f, 0.0f);
    glEndList();
    glLoadIdentity();
    glCallList(10);
    glGetFloatv(GL_MODELVIEW_MATRIX, m);
    printf("%-44s %g\n", "redefined list (calls the old one in it)", m[12]);
    glLoadIdentity();
}

static void material_in_list(void)
{
    static const GLfloat red[] = { 0.9f, 0.1f, 0.2f, 1.0f };
    GLfloat got[4];
    glNewList(11, GL_COMPILE);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, red);
    glMaterialf(GL_FRONT, GL_SHININESS, 200.0f);
    glEndList();                          check("compiled glMaterial");
    glGetMaterialfv(GL_FRONT, GL_DIFFUSE, got);
    printf("%-44s %.2f %.2f %.2f\n", "diffuse before glCallList", got[0], got[1], got[2]);
    glCallList(11);                       check("glCallList: bad shininess");
    glGetMaterialfv(GL_FRONT, GL_DIFFUSE, got);
    printf("%-44s %.2f %.2f %.2f\n", "diffuse after", got[0], got[1], got[2]);
}

static void attribute_stacks(void)
{
    int i;
    GLint depth = -1;
    glPopAttrib();                        check("glPopAttrib on an empty stack");
    for (i = 0; i < 16; i++)
        glPushAttrib(GL_ALL_ATTRIB_BITS);
    check("16 pushes");
    glPushAttrib(GL_ALL_ATTRIB_BITS);     check("17th push");
    show_int("GL_ATTRIB_STACK_DEPTH", GL_ATTRIB_STACK_DEPTH);
    show_int("GL_MAX_ATTRIB_STACK_DEPTH", GL_MAX_ATTRIB_STACK_DEPTH);
    for (i = 0; i < 16; i++)
        glPopAttrib();
    check("16 pops");

    glPopClientAttrib();                  check("glPopClientAttrib on an empty stack");
    for (i = 0; i < 17; i++)
        glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS);
    check("17 client pushes");
    show_int("GL_CLIENT_ATTRIB_STACK_DEPTH", GL_CLIENT_ATTRIB_STACK_DEPTH);
    for (i = 0; i < 16; i++)
        glPopClientAttrib();

    glBegin(GL_TRIANGLES);
    glPushAttrib(GL_CURRENT_BIT);
    glEnd();                              check("glPushAttrib inside glBegin");
    glBegin(GL_TRIANGLES);
    glNewList(12, GL_COMPILE);
    glEnd();                              check("glNewList inside glBegin");
    glBegin(GL_TRIANGLES);
    glGenLists(1);
    glEnd();                              check("glGenLists inside glBegin");

    glPushAttrib(GL_DEPTH_BUFFER_BIT | GL_VIEWPORT_BIT);
    glDepthFunc(GL_GREATER);
    glViewport(1, 2, 3, 4);
    glCullFace(GL_FRONT);
    glPopAttrib();
    show_int("GL_DEPTH_FUNC restored", GL_DEPTH_FUNC);
    show_int("GL_VIEWPORT width restored", GL_VIEWPORT);
    show_int("GL_CULL_FACE_MODE kept (not pushed)", GL_CULL_FACE_MODE);
    glCullFace(GL_BACK);

    glPixelStorei(GL_PACK_ALIGNMENT, 2);
    glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
    glPixelStorei(GL_PACK_ALIGNMENT, 8);
    glEnableClientState(GL_VERTEX_ARRAY);
    glPopClientAttrib();
    show_int("GL_PACK_ALIGNMENT restored", GL_PACK_ALIGNMENT);
    printf("%-44s %d\n", "GL_VERTEX_ARRAY kept (not pushed)", glIsEnabled(GL_VERTEX_ARRAY));
    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
    glDisableClientState(GL_VERTEX_ARRAY);
    glPopClientAttrib();
    printf("%-44s %d\n", "GL_VERTEX_ARRAY restored", glIsEnabled(GL_VERTEX_ARRAY));
    /* per-fragment and fog state: restored by their groups, recorded in lists */
    glPushAttrib(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT | GL_FOG_BIT);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glAlphaFunc(GL_GREATER, 0.5f);
    glStencilFunc(GL_EQUAL, 3, 0x0F);
    glStencilOp(GL_INCR, GL_DECR, GL_REPLACE);
    glFogf(GL_FOG_DENSITY, 0.25f);
    glPopAttrib();
    show_int("GL_BLEND_DST restored", GL_BLEND_DST);
    show_int("GL_ALPHA_TEST_FUNC restored", GL_ALPHA_TEST_FUNC);
    show_int("GL_STENCIL_FUNC restored", GL_STENCIL_FUNC);
    show_int("GL_STENCIL_PASS_DEPTH_PASS restored", GL_STENCIL_PASS_DEPTH_PASS);
    glNewList(13, GL_COMPILE);
    glBlendFunc(GL_DST_COLOR, GL_ONE);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glStencilMask(0x3);
    glEndList();
    show_int("GL_BLEND_SRC after compiling glBlendFunc", GL_BLEND_SRC);
    glCallList(13);
    show_int("  after glCallList", GL_BLEND_SRC);
    show_int("  GL_FOG_MODE", GL_FOG_MODE);
    show_int("  GL_STENCIL_WRITEMASK", GL_STENCIL_WRITEMASK);
    glBlendFunc(GL_ONE, GL_ZERO);
    glGetIntegerv(GL_CLIENT_ATTRIB_STACK_DEPTH, &depth);
    check("end");
    printf("%-44s %d\n", "client stack depth at the end", depth);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
    glutInitWindowSize(64, 64);
    glutCreateWindow("list errors");
    list_management();
    recorded_errors();
    material_in_list();
    attribute_stacks();
    return 0;
}
