/* feedback_tokens: GL_FEEDBACK mode. Draws points, lines, strips, loops, triangles, quads,
 * polygons (some clipped, some culled) in every feedback type and prints the
 * feedback buffers token by token. The harness compares this stdout with OSMesa softpipe's.
 * Floats are printed with %.3f so that last-bit differences in window coordinates do not
 * matter; tokens, vertex counts, ordering and clipping must be identical. */
#include <GL/glut.h>
#include <stdio.h>

#define BUFSIZE 4096
static GLfloat buffer[BUFSIZE];

static const char *token_name(int token)
{
    switch (token) {
    case GL_POINT_TOKEN: return "POINT";
    case GL_LINE_TOKEN: return "LINE";
    case GL_LINE_RESET_TOKEN: return "LINE_RESET";
    case GL_POLYGON_TOKEN: return "POLYGON";
    case GL_BITMAP_TOKEN: return "BITMAP";
    case GL_DRAW_PIXEL_TOKEN: return "DRAW_PIXEL";
    case GL_COPY_PIXEL_TOKEN: return "COPY_PIXEL";
    case GL_PASS_THROUGH_TOKEN: return "PASS_THROUGH";
    default: return NULL;
    }
}

/* Values per vertex for each feedback type. */
static int vertex_size(GLenum type)
{
    switch (type) {
    case GL_2D: return 2;
    case GL_3D: return 3;
    case GL_3D_COLOR: return 7;
    case GL_3D_COLOR_TEXTURE: return 11;
    default: return 12; /* GL_4D_COLOR_TEXTURE */
    }
}

static void print_vertex(const GLfloat *v, int n)
{
    int i;
    printf("   ");
    for (i = 0; i < n; i++)
        printf(" %.3f", v[i]);
    printf("\n");
}

/* Prints `count` values of the buffer, parsing tokens. */
static void print_buffer(GLint count, GLenum type)
{
    int i = 0, n = vertex_size(type);
    while (i < count) {
        int token = (int)buffer[i++];
        const char *name = token_name(token);
        if (!name) {
            printf("  ? %.3f\n", buffer[i - 1]);
            continue;
        }
        printf("  %s", name);
        if (token == GL_PASS_THROUGH_TOKEN) {
            printf(" %.3f\n", buffer[i++]);
        } else if (token == GL_POLYGON_TOKEN) {
            int k, verts = (int)buffer[i++];
            printf(" %d\n", verts);
            for (k = 0; k < verts && i + n <= count; k++, i += n)
                print_vertex(buffer + i, n);
        } else {
            int k, verts = (token == GL_POINT_TOKEN || token == GL_BITMAP_TOKEN || token == GL_DRAW_PIXEL_TOKEN
                            || token == GL_COPY_PIXEL_TOKEN) ? 1 : 2;
            printf("\n");
            for (k = 0; k < verts && i + n <= count; k++, i += n)
                print_vertex(buffer + i, n);
        }
    }
}

static void begin_case(const char *title, GLenum type, GLsizei size)
{
    printf("== %s\n", title);
    glFeedbackBuffer(size, type, buffer);
    glRenderMode(GL_FEEDBACK);
}

/* Leaves feedback mode and prints what it wrote; after an overflow, the whole buffer of
 * `size` values. */
static void end_case(GLenum type, GLint size)
{
    GLint count = glRenderMode(GL_RENDER);
    GLenum error = glGetError();
    printf("  count %d error 0x%x\n", count, error);
    print_buffer(count < 0 ? size : count, type);
}

static void ortho(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 100.0, 0.0, 100.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void perspective(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(60.0, 1.0, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.5, 1.0, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
}

static void basic_primitives(void)
{
    ortho();
    begin_case("GL_2D points, lines, triangle, pass-through", GL_2D, BUFSIZE);
    glBegin(GL_POINTS);
    glVertex2f(10.5, 20.5);
    glVertex2f(150.0, 20.0); /* outside: clipped away */
    glVertex2f(30.25, 40.75);
    glEnd();
    glPassThrough(7.0);
    glBegin(GL_LINES);
    glVertex2f(10.0, 10.0);
    glVertex2f(90.0, 80.0);
    glVertex2f(-20.0, 50.0); /* starts outside the left edge */
    glVertex2f(50.0, 50.0);
    glEnd();
    glPassThrough(-2.5);
    glBegin(GL_TRIANGLES);
    glVertex2f(10.0, 10.0);
    glVertex2f(60.0, 15.0);
    glVertex2f(30.0, 70.0);
    glEnd();
    end_case(GL_2D, BUFSIZE);
}

static void strips_and_loops(void)
{
    ortho();
    begin_case("GL_3D line strip, line loop, lines", GL_3D, BUFSIZE);
    glBegin(GL_LINE_STRIP);
    glVertex3f(10.0, 10.0, 0.5);
    glVertex3f(20.0, 30.0, 0.0);
    glVertex3f(40.0, 35.0, -0.5);
    glVertex3f(60.0, 10.0, 0.25);
    glEnd();
    glBegin(GL_LINE_LOOP);
    glVertex3f(70.0, 70.0, 0.0);
    glVertex3f(90.0, 70.0, 0.1);
    glVertex3f(80.0, 90.0, 0.2);
    glEnd();
    glBegin(GL_LINE_STRIP); /* crosses the right edge and comes back */
    glVertex3f(80.0, 50.0, 0.0);
    glVertex3f(120.0, 55.0, 0.0);
    glVertex3f(90.0, 60.0, 0.0);
    glEnd();
    end_case(GL_3D, BUFSIZE);
}

static void polygons_in_perspective(void)
{
    perspective();
    begin_case("GL_3D_COLOR quads, polygon, strip, fan in perspective", GL_3D_COLOR, BUFSIZE);
    glBegin(GL_QUADS);
    glColor3f(1.0, 0.0, 0.0); glVertex3f(-1.0, -1.0, 0.0);
    glColor3f(0.0, 1.0, 0.0); glVertex3f(1.0, -1.0, 0.0);
    glColor3f(0.0, 0.0, 1.0); glVertex3f(1.0, 1.0, -1.0);
    glColor3f(1.0, 1.0, 1.0); glVertex3f(-1.0, 1.0, -1.0);
    glEnd();
    glBegin(GL_POLYGON);
    glColor3f(0.2, 0.4, 0.6);
    glVertex3f(0.0, 0.0, 1.0);
    glVertex3f(0.5, 0.1, 1.0);
    glColor3f(0.9, 0.1, 0.3);
    glVertex3f(0.6, 0.6, 1.0);
    glVertex3f(0.2, 0.9, 1.0);
    glVertex3f(-0.2, 0.5, 1.0);
    glEnd();
    glBegin(GL_TRIANGLE_STRIP);
    glColor4f(0.5, 0.5, 0.5, 0.5);
    glVertex3f(-2.0, -1.0, 0.5);
    glVertex3f(-2.0, 0.0, 0.5);
    glColor4f(1.0, 0.5, 0.0, 1.0);
    glVertex3f(-1.5, -1.0, 0.5);
    glVertex3f(-1.5, 0.0, 0.5);
    glEnd();
    glBegin(GL_TRIANGLE_FAN);
    glColor3f(1.0, 1.0, 0.0);
    glVertex3f(1.5, 0.0, 0.0);
    glVertex3f(2.0, 0.0, 0.0);
    glVertex3f(2.0, 0.5, 0.0);
    glVertex3f(1.5, 0.7, 0.0);
    glEnd();
    glBegin(GL_QUAD_STRIP);
    glColor3f(0.0, 1.0, 1.0);
    glVertex3f(-0.5, -1.5, 0.0);
    glVertex3f(-0.5, -1.2, 0.0);
    glVertex3f(0.5, -1.5, 0.0);
    glVertex3f(0.5, -1.2, 0.0);
    glEnd();
    end_case(GL_3D_COLOR, BUFSIZE);
}

static void clipped_triangles(void)
{
    ortho();
    begin_case("GL_3D_COLOR triangles clipped by the window edges and the near plane", GL_3D_COLOR, BUFSIZE);
    glBegin(GL_TRIANGLES);
    glColor3f(1.0, 0.0, 0.0); glVertex3f(-30.0, 50.0, 0.0);
    glColor3f(0.0, 1.0, 0.0); glVertex3f(40.0, 20.0, 0.0);
    glColor3f(0.0, 0.0, 1.0); glVertex3f(40.0, 80.0, 0.0);
    /* a corner cut off by two edges */
    glColor3f(1.0, 1.0, 0.0); glVertex3f(80.0, 80.0, 0.0);
    glColor3f(0.0, 1.0, 1.0); glVertex3f(130.0, 90.0, 0.0);
    glColor3f(1.0, 0.0, 1.0); glVertex3f(90.0, 130.0, 0.0);
    /* through the near plane (z = 1 is -near in eye space) */
    glColor3f(1.0, 1.0, 1.0); glVertex3f(10.0, 60.0, -3.0);
    glColor3f(0.0, 0.0, 0.0); glVertex3f(30.0, 60.0, 0.5);
    glColor3f(0.5, 0.5, 0.5); glVertex3f(20.0, 90.0, 0.5);
    glEnd();
    end_case(GL_3D_COLOR, BUFSIZE);
}

/* Lighting is left out of this program: feedback mode with GL_LIGHTING on crashes OSMesa
 * softpipe 22.3.6 (the reference), so a lit feedback buffer cannot be compared. */
static void culled(void)
{
    perspective();
    begin_case("GL_3D_COLOR culled back faces", GL_3D_COLOR, BUFSIZE);
    glEnable(GL_CULL_FACE);
    glBegin(GL_TRIANGLES);
    glVertex3f(0.0, 0.0, 0.0); /* clockwise: culled */
    glVertex3f(0.0, 1.0, 0.0);
    glVertex3f(1.0, 0.0, 0.0);
    glVertex3f(0.0, 0.0, 0.0); /* counter-clockwise: kept */
    glVertex3f(1.0, 0.0, 0.0);
    glVertex3f(0.0, 1.0, 0.0);
    glEnd();
    glCullFace(GL_FRONT);
    glBegin(GL_QUADS); /* front-facing quad crossing the left edge: culled after clipping */
    glVertex3f(-4.0, -0.5, 0.0);
    glVertex3f(-1.0, -0.5, 0.0);
    glVertex3f(-1.0, 0.5, 0.0);
    glVertex3f(-4.0, 0.5, 0.0);
    glEnd();
    glBegin(GL_QUADS); /* the same quad back-facing: kept, clipped */
    glVertex3f(-4.0, -0.5, 0.0);
    glVertex3f(-4.0, 0.5, 0.0);
    glVertex3f(-1.0, 0.5, 0.0);
    glVertex3f(-1.0, -0.5, 0.0);
    glEnd();
    glCullFace(GL_BACK);
    glDisable(GL_CULL_FACE);
    end_case(GL_3D_COLOR, BUFSIZE);
}

static void texture_and_4d(void)
{
    ortho();
    begin_case("GL_3D_COLOR_TEXTURE", GL_3D_COLOR_TEXTURE, BUFSIZE);
    glBegin(GL_TRIANGLES);
    glColor3f(0.25, 0.5, 0.75);
    glTexCoord2f(0.0, 0.0); glVertex2f(10.0, 10.0);
    glTexCoord2f(1.0, 0.0); glVertex2f(50.0, 10.0);
    glTexCoord3f(0.5, 1.0, 0.5); glVertex2f(30.0, 40.0);
    glEnd();
    glBegin(GL_POINTS);
    glTexCoord4f(0.1, 0.2, 0.3, 0.4);
    glVertex2f(5.0, 5.0);
    glEnd();
    end_case(GL_3D_COLOR_TEXTURE, BUFSIZE);

    perspective();
    begin_case("GL_4D_COLOR_TEXTURE", GL_4D_COLOR_TEXTURE, BUFSIZE);
    glBegin(GL_LINES);
    glColor3f(1.0, 0.5, 0.25);
    glTexCoord2f(0.5, 0.5);
    glVertex3f(-1.0, 0.0, 1.0);
    glVertex3f(1.0, 0.5, -2.0);
    glEnd();
    glBegin(GL_POINTS);
    glVertex4f(0.5, 0.5, 0.0, 2.0);
    glEnd();
    end_case(GL_4D_COLOR_TEXTURE, BUFSIZE);
}

static void overflow_and_errors(void)
{
    int i;
    ortho();
    for (i = 0; i < BUFSIZE; i++)
        buffer[i] = -1.0;
    begin_case("overflow: buffer of 10 values", GL_3D, 10);
    glBegin(GL_TRIANGLES);
    glVertex2f(10.0, 10.0);
    glVertex2f(60.0, 15.0);
    glVertex2f(30.0, 70.0);
    glEnd();
    glPassThrough(1.0);
    /* glFeedbackBuffer inside feedback mode is an error */
    glFeedbackBuffer(BUFSIZE, GL_3D, buffer);
    printf("  glFeedbackBuffer in feedback mode: error 0x%x\n", glGetError());
    end_case(GL_3D, 10);
    printf("  the first 12 values:");
    for (i = 0; i < 12; i++)
        printf(" %.3f", buffer[i]);
    printf("\n");

    printf("== errors and queries\n");
    glFeedbackBuffer(16, 0x1234, buffer);
    printf("  bad type: error 0x%x\n", glGetError());
    glFeedbackBuffer(-1, GL_2D, buffer);
    printf("  negative size: error 0x%x\n", glGetError());
    {
        GLint result = glRenderMode(0x1234);
        GLenum error = glGetError();
        printf("  glRenderMode(bad) = %d error 0x%x\n", result, error);
    }
    glFeedbackBuffer(16, GL_3D_COLOR, buffer);
    glRenderMode(GL_FEEDBACK);
    {
        GLint mode, size, type;
        glGetIntegerv(GL_RENDER_MODE, &mode);
        glGetIntegerv(GL_FEEDBACK_BUFFER_SIZE, &size);
        glGetIntegerv(GL_FEEDBACK_BUFFER_TYPE, &type);
        printf("  render mode 0x%x size %d type 0x%x error 0x%x\n", mode, size, type, glGetError());
    }
    glPassThrough(3.0);
    printf("  back to render: %d\n", glRenderMode(GL_RENDER));
    printf("  the pass-through: %.3f %.3f\n", buffer[0], buffer[1]);
    printf("  render -> render: %d\n", glRenderMode(GL_RENDER));
    glRenderMode(GL_FEEDBACK);
    glFeedbackBuffer(16, GL_2D, buffer);
    printf("  glFeedbackBuffer in feedback mode: error 0x%x\n", glGetError());
    glRenderMode(GL_RENDER);
    glPassThrough(4.0); /* ignored in render mode */
    printf("  pass-through in render mode: error 0x%x\n", glGetError());
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT);
    basic_primitives();
    strips_and_loops();
    polygons_in_perspective();
    clipped_triangles();
    culled();
    texture_and_4d();
    overflow_and_errors();
    fflush(stdout);
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(100, 100);
    glutCreateWindow("feedback_tokens");
    glViewport(0, 0, 100, 100);
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
