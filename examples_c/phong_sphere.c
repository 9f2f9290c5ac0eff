/* phong_sphere: the lecture's last slides, "Phong shading ... not in
 * OpenGL". glint offers per-pixel (Phong) shading through the
 * GL_WIN_phong_shading extension's enum: glShadeModel(GL_PHONG_WIN).
 * Left: GL_SMOOTH (Gouraud) on a coarse sphere, where the highlight is
 * smeared along the polygons. Right: GL_PHONG_WIN, where the normal is
 * interpolated and lit per pixel, giving a round highlight.
 *
 * On an OpenGL without the extension (plain Mesa) glShadeModel(GL_PHONG_WIN)
 * is rejected with GL_INVALID_ENUM and the right half stays Gouraud shaded;
 * the program still compiles and runs.
 *
 * Build: glint cc phong_sphere.c -o phong_sphere */
#include <stdio.h>
#include <stdlib.h>
#include <GL/glut.h>

#ifndef GL_PHONG_WIN
#define GL_PHONG_WIN 0x80EA
#endif

static void half(int x, GLenum model)
{
    glViewport(x, 0, 300, 300);
    glShadeModel(model);
    glutSolidSphere(1.0, 12, 8);
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    half(0, GL_SMOOTH);
    half(300, GL_PHONG_WIN);
    if (glGetError() == GL_INVALID_ENUM)
        fprintf(stderr, "phong_sphere: GL_PHONG_WIN not supported here, "
                        "right half is Gouraud shaded\n");
    glutSwapBuffers();
}

static void keyboard(unsigned char key, int x, int y)
{
    if (key == 'q' || key == 27)
        exit(0);
}

static void init(void)
{
    GLfloat light_position[] = {1.0, 1.0, 2.0, 0.0};
    GLfloat mat_amb_diff[] = {0.8, 0.2, 0.2, 1.0};
    GLfloat mat_specular[] = {1.0, 1.0, 1.0, 1.0};
    GLfloat shininess[] = {40.0};

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, 1.0, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, light_position);
    gluLookAt(0.0, 0.0, 3.5, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);

    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, mat_amb_diff);
    glMaterialfv(GL_FRONT, GL_SPECULAR, mat_specular);
    glMaterialfv(GL_FRONT, GL_SHININESS, shininess);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(600, 300);
    glutCreateWindow("Gouraud vs Phong");
    init();
    glutDisplayFunc(display);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
