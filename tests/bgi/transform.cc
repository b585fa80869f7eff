// 2-D transformations of a triangle with 3x3 homogeneous matrices, a menu read with cin, in C++.
#include <iostream>
#include <graphics.h>
#include <math.h>
using namespace std;

float tri[3][3];

void multiply(float a[3][3], float b[3][3], float c[3][3])
{
	for (int i = 0; i < 3; i++)
		for (int j = 0; j < 3; j++) {
			c[i][j] = 0;
			for (int k = 0; k < 3; k++)
				c[i][j] += a[i][k] * b[k][j];
		}
}

void draw(float p[3][3], int colour)
{
	setcolor(colour);
	for (int i = 0; i < 3; i++) {
		int j = (i + 1) % 3;
		line(round(p[0][i]), round(p[1][i]), round(p[0][j]), round(p[1][j]));
	}
}

void translation(float m[3][3], float tx, float ty)
{
	float t[3][3] = {{1, 0, tx}, {0, 1, ty}, {0, 0, 1}};
	for (int i = 0; i < 3; i++)
		for (int j = 0; j < 3; j++)
			m[i][j] = t[i][j];
}

int main()
{
	int gd = DETECT, gm, choice, colour = LIGHTGREEN;
	initgraph(&gd, &gm, "C:\\TC\\BGI");
	cout << "Enter the triangle (x1 y1 x2 y2 x3 y3): ";
	for (int i = 0; i < 3; i++) {
		cin >> tri[0][i] >> tri[1][i];
		tri[2][i] = 1;
	}
	draw(tri, WHITE);
	for (;;) {
		cout << "1. Translation 2. Rotation 3. Scaling 4. Exit\nEnter your choice: ";
		if (!(cin >> choice) || choice == 4)
			break;
		float m[3][3], back[3][3], tmp[3][3], out[3][3];
		if (choice == 1) {
			float tx, ty;
			cout << "Enter tx ty: ";
			cin >> tx >> ty;
			translation(m, tx, ty);
		} else if (choice == 2) {
			float angle, px, py;
			cout << "Enter the angle and the pivot (deg x y): ";
			cin >> angle >> px >> py;
			float r = angle * M_PI / 180;
			float rot[3][3] = {{cos(r), -sin(r), 0}, {sin(r), cos(r), 0}, {0, 0, 1}};
			translation(back, px, py);
			multiply(back, rot, tmp);
			translation(back, -px, -py);
			multiply(tmp, back, m);
		} else if (choice == 3) {
			float sx, sy, fx, fy;
			cout << "Enter sx sy and the fixed point: ";
			cin >> sx >> sy >> fx >> fy;
			float s[3][3] = {{sx, 0, 0}, {0, sy, 0}, {0, 0, 1}};
			translation(back, fx, fy);
			multiply(back, s, tmp);
			translation(back, -fx, -fy);
			multiply(tmp, back, m);
		} else {
			cout << "Wrong choice" << endl;
			continue;
		}
		multiply(m, tri, out);
		draw(out, colour++);
	}
	getch();
	closegraph();
	return 0;
}
