/* array_interleaved: every one of the 14 glInterleavedArrays formats draws a quad (colours and
 * normals where the format has them, lit when it has normals), tightly packed and, for three of
 * them, with a larger stride; glInterleavedArrays also switches the other arrays off. */
#include <GL/glut.h>
#include <string.h>

static const GLenum formats[14] = {
    GL_V2F, GL_V3F, GL_C4UB_V2F, GL_C4UB_V3F, GL_C3F_V3F, GL_N3F_V3F, GL_C4F_N3F_V3F,
    GL_T2F_V3F, GL_T4F_V4F, GL_T2F_C4UB_V3F, GL_T2F_C3F_V3F, GL_T2F_N3F_V3F,
    GL_T2F_C4F_N3F_V3F, GL_T4F_C4F_N3F_V4F,
};
/* texture, colour (4 = ubyte), normal and vertex component counts of each format */
static const int layout[14][5] = {
    {0, 0, 0, 0, 2}, {0, 0, 0, 0, 3}, {0, 4, 1, 0, 2}, {0, 4, 1, 0, 3}, {0, 3, 0, 0, 3},
    {0, 0, 0, 1, 3}, {0, 4, 0, 1, 3}, {2, 0, 0, 0, 3}, {4, 0, 0, 0, 4}, {2, 4, 1, 0, 3},
    {2, 3, 0, 0, 3}, {2, 0, 0, 1, 3}, {2, 4, 0, 1, 3}, {4, 4, 0, 1, 4},
};

static unsigned char buffer[4 * 128];

/* Fills four vertices of format f (with `pad` extra bytes each) for a quad at (x, y). */
static int fill(int f, int pad, float x, float y)
{
    int v, k, at = 0;
    const int *l = layout[f];
    for (v = 0; v < 4; v++) {
        float px = x + (v == 1 || v == 2 ? 50 : 0), py = y + (v >= 2 ? 50 : 0);
        float tc[4] = { 0.5f, 0.5f, 0, 1 };
        float col[4] = { v == 0 || v == 3 ? 1.0f : 0.2f, v >= 2 ? 0.9f : 0.1f, v == 1 ? 1.0f : 0.3f, 1 };
        float n[3] = { (v - 1.5f) * 0.3f, 0.2f, 0.9f };
        float pos[4] = { px, py, 0, 1 };
        memcpy(buffer + at, tc, l[0] * sizeof(float));
        at += l[0] * sizeof(float);
        if (l[2]) {
            for (k = 0; k < 4; k++)
                buffer[at + k] = (unsigned char)(col[k] * 255);
            at += 4;
        } else {
            memcpy(buffer + at, col, l[1] * sizeof(float));
            at += l[1] * sizeof(float);
        }
        if (l[3]) {
            memcpy(buffer + at, n, sizeof n);
            at += sizeof n;
        }
        memcpy(buffer + at, pos, l[4] * sizeof(float));
        at += l[4] * sizeof(float) + pad;
    }
    return at / 4;
}

static void display(void)
{
    int f;
    static const GLfloat light_pos[4] = { 0, 0, 1, 0 };
    glClear(GL_COLOR_BUFFER_BIT);
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
    glEnable(GL_LIGHT0);
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    /* a normal array left on from before must be switched off by formats without normals */
    glEnableClientState(GL_NORMAL_ARRAY);
    for (f = 0; f < 17; f++) {
        int format = f < 14 ? f : (f - 14) * 5 + 2;
        int pad = f < 14 ? 0 : 12;
        int stride = fill(format, pad, 10 + (f % 4) * 60, 10 + (f / 4) * 60);
        int has_normal = layout[format][3];
        glColor3f(0.8f, 0.8f, 0.8f);
        glInterleavedArrays(formats[format], pad ? stride : 0, buffer);
        if (has_normal) {
            glEnable(GL_LIGHTING);
            if (layout[format][1])
                glEnable(GL_COLOR_MATERIAL);
        }
        glDrawArrays(GL_QUADS, 0, 4);
        glDisable(GL_COLOR_MATERIAL);
        glDisable(GL_LIGHTING);
    }
    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, w, 0, h, -1, 1);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
    glutInitWindowSize(256, 320);
    glutCreateWindow("array_interleaved");
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
