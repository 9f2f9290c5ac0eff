/* eval_surface: two-dimensional evaluators, the Red Book bezmesh style. A bicubic
 * GL_MAP2_VERTEX_3 patch, lit, with GL_AUTO_NORMAL and glEvalMesh2(GL_FILL) over
 * glMapGrid2f(20, ...); beside it the same patch as glEvalMesh2(GL_LINE) and GL_POINT with a
 * GL_MAP2_COLOR_4 map, a patch of unequal orders (3 x 5) lit through a GL_MAP2_NORMAL map, and a
 * strip drawn with glEvalCoord2f calls. */
#include <GL/glut.h>

static GLfloat ctrlpoints[4][4][3] = {
    { {-1.5, -1.5, 4.0}, {-0.5, -1.5, 2.0}, {0.5, -1.5, -1.0}, {1.5, -1.5, 2.0} },
    { {-1.5, -0.5, 1.0}, {-0.5, -0.5, 3.0}, {0.5, -0.5, 0.0}, {1.5, -0.5, -1.0} },
    { {-1.5, 0.5, 4.0}, {-0.5, 0.5, 0.0}, {0.5, 0.5, 3.0}, {1.5, 0.5, 4.0} },
    { {-1.5, 1.5, -2.0}, {-0.5, 1.5, -2.0}, {0.5, 1.5, 0.0}, {1.5, 1.5, -1.0} }
};
static GLfloat corner_colors[2][2][4] = {
    { {1.0, 0.0, 0.0, 1.0}, {0.0, 1.0, 0.0, 1.0} },
    { {0.0, 0.0, 1.0, 1.0}, {1.0, 1.0, 0.0, 1.0} }
};
static GLfloat wave[3][5][3];
static GLfloat up_normals[2][2][3] = { { {0, 0, 1}, {0.6, 0, 0.8} }, { {0, 0.6, 0.8}, {0, 0, 1} } };

static void lights(void)
{
    GLfloat ambient[] = { 0.2, 0.2, 0.2, 1.0 };
    GLfloat position[] = { 0.0, 0.0, 2.0, 1.0 };
    GLfloat mat_diffuse[] = { 0.6, 0.6, 0.6, 1.0 };
    GLfloat mat_specular[] = { 1.0, 1.0, 1.0, 1.0 };
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_AMBIENT, ambient);
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, mat_diffuse);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, mat_specular);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 50.0);
}

static void view(int x, int y)
{
    glViewport(x, y, 160, 160);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-4.0, 4.0, -4.0, 4.0, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glRotatef(85.0, 1.0, 1.0, 1.0);
}

static void display(void)
{
    int i, j;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 4, 0, 1, 12, 4, &ctrlpoints[0][0][0]);
    glEnable(GL_MAP2_VERTEX_3);

    /* top left: the lit patch */
    view(0, 160);
    lights();
    glEnable(GL_AUTO_NORMAL);
    glMapGrid2f(20, 0.0, 1.0, 20, 0.0, 1.0);
    glEvalMesh2(GL_FILL, 0, 20, 0, 20);
    glDisable(GL_AUTO_NORMAL);
    glDisable(GL_LIGHTING);

    /* top right: mesh lines coloured by a bilinear colour map, part of the grid as points */
    view(160, 160);
    glMap2f(GL_MAP2_COLOR_4, 0, 1, 4, 2, 0, 1, 8, 2, &corner_colors[0][0][0]);
    glEnable(GL_MAP2_COLOR_4);
    glMapGrid2f(10, 0.0, 1.0, 8, 0.0, 1.0);
    glEvalMesh2(GL_LINE, 0, 10, 0, 8);
    glPointSize(4.0);
    glMapGrid2d(5, 0.0, 1.0, 5, 0.0, 1.0);
    glEvalMesh2(GL_POINT, 1, 4, 1, 4);
    glPointSize(1.0);
    glDisable(GL_MAP2_COLOR_4);

    /* bottom left: orders 3 x 5 over a non-unit domain, lit through an evaluated normal map */
    view(0, 0);
    for (i = 0; i < 3; i++)
        for (j = 0; j < 5; j++) {
            wave[i][j][0] = -2.0 + 2.0 * i;
            wave[i][j][1] = -2.0 + 1.0 * j;
            wave[i][j][2] = (i == 1 ? 2.0 : -1.0) * ((j % 2) ? 1.0 : -0.5);
        }
    glMap2f(GL_MAP2_VERTEX_3, -1, 1, 15, 3, 2, 4, 3, 5, &wave[0][0][0]);
    glMap2f(GL_MAP2_NORMAL, -1, 1, 6, 2, 2, 4, 3, 2, &up_normals[0][0][0]);
    glEnable(GL_MAP2_NORMAL);
    lights();
    glMapGrid2f(12, -1.0, 1.0, 16, 2.0, 4.0);
    glEvalMesh2(GL_FILL, 0, 12, 0, 16);
    glDisable(GL_MAP2_NORMAL);
    glDisable(GL_LIGHTING);

    /* bottom right: the first patch again, AUTO_NORMAL and hand-made strips of glEvalCoord2f */
    view(160, 0);
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 4, 0, 1, 12, 4, &ctrlpoints[0][0][0]);
    lights();
    glEnable(GL_AUTO_NORMAL);
    for (j = 0; j < 8; j++) {
        glBegin(GL_QUAD_STRIP);
        for (i = 0; i <= 8; i++) {
            glEvalCoord2f(i / 8.0f, j / 8.0f);
            glEvalCoord2f(i / 8.0f, (j + 1) / 8.0f);
        }
        glEnd();
    }
    glDisable(GL_AUTO_NORMAL);
    glDisable(GL_LIGHTING);
    glDisable(GL_MAP2_VERTEX_3);
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(320, 320);
    glutCreateWindow("eval_surface");
    glClearColor(0.0, 0.0, 0.0, 0.0);
    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_SMOOTH);
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
