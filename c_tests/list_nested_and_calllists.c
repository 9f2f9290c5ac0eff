/* list_nested_and_calllists: text-like drawing with glCallLists. glGenLists(256) reserves one
 * list per byte; the codes '0'..'9' and 'A'..'F' get a glyph (a 2x2 cell pattern of the digit's
 * bits over an underline, then a glTranslatef advance). Each row draws through another type:
 * GL_UNSIGNED_BYTE, GL_BYTE (negative offsets from a shifted glListBase), GL_SHORT,
 * GL_UNSIGNED_SHORT, GL_INT, GL_UNSIGNED_INT, GL_FLOAT, GL_2_BYTES, GL_3_BYTES and GL_4_BYTES.
 * Codes without a glyph (the space) are empty or undefined lists and draw nothing. Nested
 * lists: a "word" list that calls glCallLists takes the list base in effect when it runs, and
 * a list that sets glListBase and calls the word twice; glPushAttrib(GL_LIST_BIT) restores the
 * base. */
#include <GL/glut.h>
#include <string.h>

static GLuint base;

static void cell(float x, float y)
{
    glRectf(x, y, x + 5.0f, y + 6.0f);
}

static void build_glyphs(void)
{
    const char *codes = "0123456789ABCDEF";
    int i;
    base = glGenLists(256);
    for (i = 0; i < 16; i++) {
        glNewList(base + (GLuint)codes[i], GL_COMPILE);
        glColor3f(i & 1 ? 1.0f : 0.35f, i & 2 ? 1.0f : 0.35f, i & 4 ? 1.0f : 0.35f);
        if (i & 1) cell(0.0f, 9.0f);
        if (i & 2) cell(6.0f, 9.0f);
        if (i & 4) cell(0.0f, 2.0f);
        if (i & 8) cell(6.0f, 2.0f);
        glColor3f(0.9f, 0.6f, 0.2f);
        glRectf(0.0f, 0.0f, 11.0f, 1.0f);
        glTranslatef(14.0f, 0.0f, 0.0f);
        glEndList();
    }
}

static int row;

static void start_row(void)
{
    glLoadIdentity();
    glTranslatef(6.25f, 300.25f - 19.0f * row++, 0.0f);
}

static void display(void)
{
    static const GLbyte bytes[] = { '0' - 100, '5' - 100, 'A' - 100, 'F' - 100 };
    static const GLshort shorts[] = { '1', '2', '3', '4', '5' };
    static const GLushort ushorts[] = { 'F', 'E', 'D', 'C' };
    static const GLint ints[] = { '9', '8', '7', ' ', '6' };
    static const GLuint uints[] = { 'B', 'A', 'D' };
    static const GLfloat floats[] = { 48.0f, 49.9f, 65.5f, 70.0f };
    static const GLubyte two[] = { 0, 'C', 0, 'A', 0, 'F', 0, 'E' };
    static const GLubyte three[] = { 0, 0, '7', 0, 0, '3' };
    static const GLubyte four[] = { 0, 0, 0, 'D', 0, 0, 0, '0', 0, 0, 0, '0', 0, 0, 0, 'D' };
    const char *all = "0123456789ABCDEF";
    GLuint word, twice;

    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_MODELVIEW);
    row = 0;
    if (!base)
        build_glyphs();

    glListBase(base);
    start_row(); glCallLists((GLsizei)strlen(all), GL_UNSIGNED_BYTE, all);
    start_row(); glCallLists(7, GL_UNSIGNED_BYTE, "12 34 5");
    glListBase(base + 100);
    start_row(); glCallLists(4, GL_BYTE, bytes);
    glListBase(base);
    start_row(); glCallLists(5, GL_SHORT, shorts);
    start_row(); glCallLists(4, GL_UNSIGNED_SHORT, ushorts);
    start_row(); glCallLists(5, GL_INT, ints);
    start_row(); glCallLists(3, GL_UNSIGNED_INT, uints);
    start_row(); glCallLists(4, GL_FLOAT, floats);
    start_row(); glCallLists(4, GL_2_BYTES, two);
    start_row(); glCallLists(2, GL_3_BYTES, three);
    start_row(); glCallLists(4, GL_4_BYTES, four);

    word = glGenLists(2);
    twice = word + 1;
    glNewList(word, GL_COMPILE);
    glCallLists(3, GL_UNSIGNED_BYTE, "ABC");
    glEndList();
    glNewList(twice, GL_COMPILE);
    glListBase(base + 2);
    glCallList(word);
    glTranslatef(10.0f, 0.0f, 0.0f);
    glCallList(word);
    glEndList();

    start_row(); glCallList(word);              /* ABC */
    glListBase(base + 1);
    start_row(); glCallList(word);              /* BCD: the base when it runs */
    glPushAttrib(GL_LIST_BIT);
    start_row(); glCallList(twice);             /* CDE CDE */
    glPopAttrib();
    start_row(); glCallList(word);              /* BCD again: the base was restored */
    glFlush();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, w, 0.0, h, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
    glutInitWindowSize(240, 320);
    glutCreateWindow("list nested and calllists");
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
