/* eval_curve: one-dimensional evaluators. The Red Book bezcurve: a cubic GL_MAP1_VERTEX_3
 * drawn as a GL_LINE_STRIP of glEvalCoord1f(i / 30.0) with its control points as GL_POINTS;
 * the same curve through glMapGrid1f + glEvalMesh1(GL_LINE) with a GL_MAP1_COLOR_4 colour ramp
 * (glMap1d), glEvalMesh1(GL_POINT) over part of the grid, glEvalPoint1, a rational quadratic
 * (GL_MAP1_VERTEX_4, w != 1) and a domain that is not [0, 1]. */
#include <GL/glut.h>

static GLfloat ctrlpoints[4][3] = {
    { -4.0, -4.0, 0.0 }, { -2.0, 4.0, 0.0 }, { 2.0, -4.0, 0.0 }, { 4.0, 4.0, 0.0 }
};
static GLdouble colors[3][4] = {
    { 1.0, 0.0, 0.0, 1.0 }, { 0.0, 1.0, 0.0, 1.0 }, { 0.2, 0.4, 1.0, 1.0 }
};
/* a quarter circle as a rational quadratic: weights 1, 1/sqrt(2), 1 (stride 5 to test strides) */
static GLfloat arc[3][5] = {
    { 4.0, 0.0, 0.0, 1.0, 99.0 }, { 2.828427, 2.828427, 0.0, 0.707107, 99.0 }, { 0.0, 4.0, 0.0, 1.0, 99.0 }
};

static void display(void)
{
    int i;
    glClear(GL_COLOR_BUFFER_BIT);

    /* top left: the Red Book curve */
    glViewport(0, 150, 150, 150);
    glMap1f(GL_MAP1_VERTEX_3, 0.0, 1.0, 3, 4, &ctrlpoints[0][0]);
    glEnable(GL_MAP1_VERTEX_3);
    glColor3f(1.0, 1.0, 1.0);
    glBegin(GL_LINE_STRIP);
    for (i = 0; i <= 30; i++)
        glEvalCoord1f((GLfloat)i / 30.0);
    glEnd();
    glPointSize(5.0);
    glColor3f(1.0, 1.0, 0.0);
    glBegin(GL_POINTS);
    for (i = 0; i < 4; i++)
        glVertex3fv(&ctrlpoints[i][0]);
    glEnd();

    /* top right: mesh lines with an evaluated colour ramp, domain [2, 5] */
    glViewport(150, 150, 150, 150);
    glMap1f(GL_MAP1_VERTEX_3, 2.0, 5.0, 3, 4, &ctrlpoints[0][0]);
    glMap1d(GL_MAP1_COLOR_4, 2.0, 5.0, 4, 3, &colors[0][0]);
    glEnable(GL_MAP1_COLOR_4);
    glMapGrid1f(25, 2.0, 5.0);
    glLineWidth(2.0);
    glEvalMesh1(GL_LINE, 0, 25);
    glLineWidth(1.0);
    glDisable(GL_MAP1_COLOR_4);

    /* bottom left: points over part of the grid, plus single glEvalPoint1 calls */
    glViewport(0, 0, 150, 150);
    glColor3f(0.0, 1.0, 1.0);
    glPointSize(3.0);
    glMapGrid1d(40, 2.0, 5.0);
    glEvalMesh1(GL_POINT, 5, 35);
    glColor3f(1.0, 0.0, 1.0);
    glPointSize(6.0);
    glBegin(GL_POINTS);
    glEvalPoint1(0);
    glEvalPoint1(20);
    glEvalPoint1(40);
    glEnd();
    glDisable(GL_MAP1_VERTEX_3);

    /* bottom right: a rational arc (VERTEX_4 beats VERTEX_3 when both are on) */
    glViewport(150, 0, 150, 150);
    glMap1f(GL_MAP1_VERTEX_4, 0.0, 1.0, 5, 3, &arc[0][0]);
    glEnable(GL_MAP1_VERTEX_3);
    glEnable(GL_MAP1_VERTEX_4);
    glColor3f(1.0, 0.5, 0.0);
    glMapGrid1f(20, 0.0, 1.0);
    glEvalMesh1(GL_LINE, 0, 20);
    glDisable(GL_MAP1_VERTEX_4);
    glDisable(GL_MAP1_VERTEX_3);
    glPointSize(1.0);
    glFlush();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
    glutInitWindowSize(300, 300);
    glutCreateWindow("eval_curve");
    glClearColor(0.0, 0.0, 0.0, 0.0);
    glShadeModel(GL_SMOOTH);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-5.0, 5.0, -5.0, 5.0, -5.0, 5.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
