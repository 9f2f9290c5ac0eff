/* tex_shadow_map: shadow mapping as a course assignment does it with GL 1.4's depth textures.
 * Pass 1 draws the scene (a floor, a teapot, a cube on a post) from the light into a 128x128
 * corner of the back buffer with polygon offset; glCopyTexImage2D(GL_DEPTH_COMPONENT) takes
 * the depth buffer into a depth texture. Pass 2 draws the scene from the camera, lit, with
 * GL_EYE_LINEAR texgen (planes given under the camera's view, so the generated coordinates
 * are world coordinates) and the texture matrix taking them into the light's clip space and
 * to [0, 1]: GL_TEXTURE_COMPARE_MODE GL_COMPARE_R_TO_TEXTURE, GL_LEQUAL, GL_DEPTH_TEXTURE_MODE
 * GL_LUMINANCE, GL_MODULATE (shadowed surfaces black, lit ones as lit). The left half uses
 * GL_NEAREST, the right GL_LINEAR (softpipe filters the depths, then compares).
 * Along the top: the depth texture itself (no comparison) as luminance, and a small depth
 * texture given from client floats under GL_DEPTH_TEXTURE_MODE GL_INTENSITY and GL_ALPHA with
 * GL_GEQUAL and GL_NOTEQUAL comparisons against a ramp of r. */
#include <GL/glut.h>

#define MAP 128
static GLuint depth_map, ramp;
static const float light_pos[] = { 3.0f, 5.0f, 2.0f, 1.0f };

static void scene(void)
{
    glPushMatrix();
    glColor3f(0.8f, 0.8f, 0.8f);
    glNormal3f(0.0f, 1.0f, 0.0f);
    glBegin(GL_QUADS);
    glVertex3f(-4.0f, 0.0f, -4.0f);
    glVertex3f(-4.0f, 0.0f, 4.0f);
    glVertex3f(4.0f, 0.0f, 4.0f);
    glVertex3f(4.0f, 0.0f, -4.0f);
    glEnd();
    glColor3f(0.9f, 0.6f, 0.3f);
    glTranslatef(-0.6f, 0.75f, 0.3f);
    glutSolidTeapot(0.8);
    glTranslatef(1.9f, 0.6f, -1.0f);
    glColor3f(0.3f, 0.7f, 0.9f);
    glutSolidCube(0.7);
    glTranslatef(0.0f, -0.9f, 0.0f);
    glScalef(0.2f, 1.1f, 0.2f);
    glutSolidCube(1.0);
    glPopMatrix();
}

static void light_view(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(60.0, 1.0, 2.0, 15.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(light_pos[0], light_pos[1], light_pos[2], 0, 0, 0, 0, 1, 0);
}

static void camera_view(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, 2.0, 1.0, 30.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(-2.0, 4.5, 8.0, 0, 0.3, 0, 0, 1, 0);
}

static void make_ramp(void)
{
    static GLfloat depths[8 * 8];
    int x, y;
    for (y = 0; y < 8; y++)
        for (x = 0; x < 8; x++)
            depths[y * 8 + x] = (x + 0.5f) / 8.0f;
    glGenTextures(1, &ramp);
    glBindTexture(GL_TEXTURE_2D, ramp);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT16, 8, 8, 0, GL_DEPTH_COMPONENT, GL_FLOAT, depths);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
}

static void shadow_pass(void)
{
    glViewport(0, 0, MAP, MAP);
    glClear(GL_DEPTH_BUFFER_BIT | GL_COLOR_BUFFER_BIT);
    light_view();
    glDisable(GL_LIGHTING);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(2.0f, 4.0f);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    scene();
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDisable(GL_POLYGON_OFFSET_FILL);
    glBindTexture(GL_TEXTURE_2D, depth_map);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 0, 0, MAP, MAP, 0);
}

static void texgen_world(void)
{
    static const GLfloat s[] = { 1, 0, 0, 0 }, t[] = { 0, 1, 0, 0 }, r[] = { 0, 0, 1, 0 }, q[] = { 0, 0, 0, 1 };
    glTexGenfv(GL_S, GL_EYE_PLANE, s);
    glTexGenfv(GL_T, GL_EYE_PLANE, t);
    glTexGenfv(GL_R, GL_EYE_PLANE, r);
    glTexGenfv(GL_Q, GL_EYE_PLANE, q);
}

static void lit_pass(int x, GLenum filter)
{
    glViewport(x, 0, 256, 128);
    camera_view();
    texgen_world(); /* under the camera's view: eye-linear gives world coordinates */
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glTranslatef(0.5f, 0.5f, 0.5f);
    glScalef(0.5f, 0.5f, 0.5f);
    gluPerspective(60.0, 1.0, 2.0, 15.0);
    gluLookAt(light_pos[0], light_pos[1], light_pos[2], 0, 0, 0, 0, 1, 0);
    glMatrixMode(GL_MODELVIEW);
    glBindTexture(GL_TEXTURE_2D, depth_map);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
    glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_LUMINANCE);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);
    glEnable(GL_TEXTURE_GEN_R);
    glEnable(GL_TEXTURE_GEN_Q);
    glEnable(GL_TEXTURE_2D);
    glEnable(GL_LIGHTING);
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
    scene();
    glDisable(GL_LIGHTING);
    glDisable(GL_TEXTURE_2D);
    glDisable(GL_TEXTURE_GEN_S);
    glDisable(GL_TEXTURE_GEN_T);
    glDisable(GL_TEXTURE_GEN_R);
    glDisable(GL_TEXTURE_GEN_Q);
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
}

static void flat_quad(float x0, float y0, float x1, float y1, float r0, float r1)
{
    glBegin(GL_QUADS);
    glTexCoord3f(0, 0, r0); glVertex2f(x0, y0);
    glTexCoord3f(1, 0, r0); glVertex2f(x1, y0);
    glTexCoord3f(1, 1, r1); glVertex2f(x1, y1);
    glTexCoord3f(0, 1, r1); glVertex2f(x0, y1);
    glEnd();
}

static void top_row(void)
{
    glViewport(0, 0, 512, 256);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 512, 0, 256, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glBindTexture(GL_TEXTURE_2D, depth_map);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_NONE);
    flat_quad(8, 136, 120, 248, 0, 0);
    glBindTexture(GL_TEXTURE_2D, ramp);
    glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_INTENSITY);
    flat_quad(136, 136, 240, 248, 0, 0);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_GEQUAL);
    flat_quad(256, 136, 360, 248, 0.0f, 1.0f);
    glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_ALPHA);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_NOTEQUAL);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glColor3f(1.0f, 0.3f, 0.2f);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    flat_quad(376, 136, 480, 248, 0.3125f, 0.3125f);
    glDisable(GL_BLEND);
    glDisable(GL_TEXTURE_2D);
    glEnable(GL_DEPTH_TEST);
}

static void display(void)
{
    glClearColor(0.2f, 0.2f, 0.3f, 1.0f);
    shadow_pass();
    glClear(GL_DEPTH_BUFFER_BIT | GL_COLOR_BUFFER_BIT);
    lit_pass(0, GL_NEAREST);
    lit_pass(256, GL_LINEAR);
    top_row();
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(512, 256);
    glutCreateWindow("tex_shadow_map");
    glGenTextures(1, &depth_map);
    make_ramp();
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHT0);
    glEnable(GL_COLOR_MATERIAL);
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
