/* tex_combine_dot3: bump mapping with GL_DOT3_RGB, as a course's multitexture lecture does it.
 * Unit 0 holds a normal map (normals of a field of bumps, packed n * 0.5 + 0.5); its
 * environment is GL_COMBINE with GL_DOT3_RGB of the texture and the primary colour, which
 * carries the light direction packed the same way per vertex (a light moving across the quad).
 * Unit 1 modulates the result with a base texture (GL_COMBINE GL_MODULATE of GL_PREVIOUS and
 * GL_TEXTURE). Right: GL_DOT3_RGBA with the light in the constant colour and an RGB scale
 * of 2, blended over a stripe so the dot product in alpha shows. */
#define GL_GLEXT_PROTOTYPES
#include <GL/glut.h>
#include <GL/glext.h>
#include <math.h>

static GLubyte normals[32][32][3], base[8][8][3];
static GLuint names[2];

static void init(void)
{
    int i, j;
    for (i = 0; i < 32; i++)
        for (j = 0; j < 32; j++) {
            float x = (j % 8 - 3.5f) / 4.0f, y = (i % 8 - 3.5f) / 4.0f;
            float z = 1.0f - x * x - y * y, n[3], len;
            if (z < 0.05f) { x = 0.0f; y = 0.0f; z = 1.0f; }
            n[0] = x; n[1] = y; n[2] = z;
            len = sqrtf(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
            normals[i][j][0] = (GLubyte)((n[0] / len * 0.5f + 0.5f) * 255.0f);
            normals[i][j][1] = (GLubyte)((n[1] / len * 0.5f + 0.5f) * 255.0f);
            normals[i][j][2] = (GLubyte)((n[2] / len * 0.5f + 0.5f) * 255.0f);
        }
    for (i = 0; i < 8; i++)
        for (j = 0; j < 8; j++) {
            base[i][j][0] = (GLubyte)(180 + (i * 9) % 70);
            base[i][j][1] = (GLubyte)(120 + (j * 13) % 90);
            base[i][j][2] = (GLubyte)(90);
        }
    glGenTextures(2, names);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, names[0]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 32, 32, 0, GL_RGB, GL_UNSIGNED_BYTE, normals);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_DOT3_RGB);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_TEXTURE);
    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_RGB, GL_SRC_COLOR);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_RGB, GL_PRIMARY_COLOR);
    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND1_RGB, GL_SRC_COLOR);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, names[1]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 8, 8, 0, GL_RGB, GL_UNSIGNED_BYTE, base);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_MODULATE);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_PREVIOUS);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_RGB, GL_TEXTURE);
    glActiveTexture(GL_TEXTURE0);
}

/* The light direction from a point of the quad, packed as a colour. */
static void light_at(float x, float y)
{
    float lx = 0.7f - x, ly = 0.6f - y, lz = 0.5f;
    float len = sqrtf(lx * lx + ly * ly + lz * lz);
    glColor3f(lx / len * 0.5f + 0.5f, ly / len * 0.5f + 0.5f, lz / len * 0.5f + 0.5f);
}

static void bumpy_quad(float x0, float y0, float size, int steps)
{
    int i, j;
    for (i = 0; i < steps; i++) {
        glBegin(GL_QUAD_STRIP);
        for (j = 0; j <= steps; j++) {
            float u = (float)j / steps, v0 = (float)i / steps, v1 = (float)(i + 1) / steps;
            light_at(u, v1);
            glMultiTexCoord2f(GL_TEXTURE0, u * 2, v1 * 2); glMultiTexCoord2f(GL_TEXTURE1, u, v1);
            glVertex2f(x0 + u * size, y0 + v1 * size);
            light_at(u, v0);
            glMultiTexCoord2f(GL_TEXTURE0, u * 2, v0 * 2); glMultiTexCoord2f(GL_TEXTURE1, u, v0);
            glVertex2f(x0 + u * size, y0 + v0 * size);
        }
        glEnd();
    }
}

static void display(void)
{
    GLfloat light[4] = { 0.3f, 0.7f, 0.85f, 1.0f };
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0.0, 2.0, 0.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glActiveTexture(GL_TEXTURE0);
    glEnable(GL_TEXTURE_2D);
    glActiveTexture(GL_TEXTURE1);
    glEnable(GL_TEXTURE_2D);
    bumpy_quad(0.02f, 0.02f, 0.96f, 8);
    glDisable(GL_TEXTURE_2D);
    glActiveTexture(GL_TEXTURE0);
    glDisable(GL_TEXTURE_2D);
    glColor3f(1.0f, 1.0f, 1.0f);
    glRectf(1.0f, 0.45f, 2.0f, 0.55f);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_DOT3_RGBA);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_RGB, GL_CONSTANT);
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, light);
    glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 2.0f);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    bumpy_quad(1.02f, 0.02f, 0.96f, 2);
    glDisable(GL_BLEND);
    glDisable(GL_TEXTURE_2D);
    glFlush();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
    glutInitWindowSize(400, 200);
    glutCreateWindow("tex_combine_dot3");
    init();
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
