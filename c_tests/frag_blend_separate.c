/* frag_blend_separate: glBlendFuncSeparate (core and EXT) with colour and
 * alpha factors that differ, the five glBlendEquation modes with constant
 * colours, and the wrapping stencil operations. The top row blends with
 * separate factors; its second half shows the alpha that blending left,
 * by drawing white with (GL_DST_ALPHA, GL_ZERO). The middle row is one cell
 * per blend equation. The bottom row counts overlaps in the stencil buffer
 * with GL_INCR_WRAP and GL_DECR_WRAP from 254 and 1, and paints each count. */
#define GL_GLEXT_PROTOTYPES
#include <GL/glut.h>
#include <GL/glext.h>

static void quad(float x0, float y0, float x1, float y1)
{
    glBegin(GL_QUADS);
    glVertex2f(x0, y0); glVertex2f(x1, y0);
    glVertex2f(x1, y1); glVertex2f(x0, y1);
    glEnd();
}

static void background(float x0, float y0, float x1, float y1)
{
    glDisable(GL_BLEND);
    glBegin(GL_QUADS);
    glColor4f(0.2, 0.3, 0.8, 1.0); glVertex2f(x0, y0);
    glColor4f(0.9, 0.9, 0.1, 0.2); glVertex2f(x1, y0);
    glColor4f(0.1, 0.7, 0.3, 0.6); glVertex2f(x1, y1);
    glColor4f(0.6, 0.1, 0.5, 0.9); glVertex2f(x0, y1);
    glEnd();
}

static void translucent_quads(float x, float y)
{
    glColor4f(1.0, 0.2, 0.1, 0.6);
    quad(x + 0.04f, y + 0.04f, x + 0.3f, y + 0.3f);
    glColor4f(0.1, 0.8, 0.9, 0.35);
    quad(x + 0.15f, y + 0.12f, x + 0.42f, y + 0.4f);
}

/* Cell i of the top row (4 cells, each with its alpha shown below it). */
static void separate_cell(int i, GLenum src_rgb, GLenum dst_rgb, GLenum src_a, GLenum dst_a)
{
    float x = -1.0f + i * 0.5f, y = 0.55f, w = 0.46f;
    background(x, y - 0.48f, x + w, y + w);
    glEnable(GL_BLEND);
    if (i == 3)
        glBlendFuncSeparateEXT(src_rgb, dst_rgb, src_a, dst_a);
    else
        glBlendFuncSeparate(src_rgb, dst_rgb, src_a, dst_a);
    translucent_quads(x, y);
    translucent_quads(x, y - 0.48f);
    /* The lower copy: replace the colour by the alpha blending left. */
    glBlendFunc(GL_DST_ALPHA, GL_ZERO);
    glColor4f(1.0, 1.0, 1.0, 1.0);
    quad(x, y - 0.48f, x + w, y - 0.02f);
}

static void equation_cell(int i, GLenum equation)
{
    float x = -1.0f + i * 0.4f, y = -0.45f, w = 0.38f;
    background(x, y, x + w, y + w);
    glEnable(GL_BLEND);
    glBlendColor(0.3, 0.6, 0.9, 0.4);
    glBlendEquation(equation);
    glBlendFunc(GL_CONSTANT_COLOR, GL_ONE_MINUS_CONSTANT_ALPHA);
    glColor4f(0.9, 0.8, 0.2, 1.0);
    quad(x + 0.03f, y + 0.03f, x + 0.25f, y + 0.25f);
    glBlendFunc(GL_ONE_MINUS_CONSTANT_COLOR, GL_CONSTANT_ALPHA);
    glColor4f(0.2, 0.8, 0.9, 0.5);
    quad(x + 0.12f, y + 0.12f, x + 0.35f, y + 0.35f);
    glBlendEquation(GL_FUNC_ADD);
}

/* Three overlapping quads counted with `op` from `start`, then each count painted. */
static void stencil_cell(int i, GLenum op, int start)
{
    static const float colors[6][3] = {
        {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0}, {0, 1, 1}, {1, 0, 1},
    };
    static const int counts[2][4] = {{254, 255, 0, 1}, {1, 0, 255, 254}};
    float x = -1.0f + i * 1.0f, y = -0.98f, w = 0.5f;
    int k;
    glDisable(GL_BLEND);
    glEnable(GL_STENCIL_TEST);
    glClearStencil(start);
    glScissor((int)((x + 1.0f) * 128.0f), 0, 128, 128);
    glEnable(GL_SCISSOR_TEST);
    glClear(GL_STENCIL_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    glStencilFunc(GL_ALWAYS, 0, 0xFF);
    glStencilOp(op, op, op);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    for (k = 0; k < 3; k++)
        quad(x + 0.05f + 0.12f * k, y + 0.05f + 0.08f * k, x + w + 0.12f * k, y + w + 0.08f * k);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    for (k = 0; k < 4; k++) {
        glStencilFunc(GL_EQUAL, counts[i][k], 0xFF);
        glColor3fv(colors[k + i * 2]);
        quad(x, y, x + 0.99f, y + 0.5f);
    }
    glDisable(GL_STENCIL_TEST);
}

static void display(void)
{
    glClearColor(0.3, 0.3, 0.3, 0.5);
    glClear(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    separate_cell(0, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ZERO);
    separate_cell(1, GL_ONE, GL_ONE, GL_ZERO, GL_ONE_MINUS_SRC_ALPHA);
    separate_cell(2, GL_DST_COLOR, GL_SRC_COLOR, GL_CONSTANT_ALPHA, GL_ONE);
    separate_cell(3, GL_SRC_ALPHA_SATURATE, GL_ONE_MINUS_CONSTANT_COLOR, GL_DST_ALPHA, GL_SRC_ALPHA);
    equation_cell(0, GL_FUNC_ADD);
    equation_cell(1, GL_FUNC_SUBTRACT);
    equation_cell(2, GL_FUNC_REVERSE_SUBTRACT);
    equation_cell(3, GL_MIN);
    equation_cell(4, GL_MAX);
    stencil_cell(0, GL_INCR_WRAP, 254);
    stencil_cell(1, GL_DECR_WRAP, 1);
    glFlush();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGBA | GLUT_STENCIL);
    glutInitWindowSize(256, 256);
    glutCreateWindow("blend separate");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
