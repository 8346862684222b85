#!/usr/bin/env python3
# docs/sliding-speed-estimate.md, section 3: the bulk constant C_b of a thin cap's lubrication drag,
# F = (3 pi mu v a / theta) (ln(a/eps) + C_b), by shooting on the pressure's cos(phi) mode. Standard
# library only; prints C_b for cutoffs eps/a = 1e-2 ... 1e-6 (0.59).
# Lubrication drag of a thin spherical cap h = c(1-r^2) (a=1) translating at v on a no-slip wall.
# Pi'' system: y1 = Pi, y2 = r H^3 Pi';  y1' = y2/(r H^3), y2' = r^2*s_p + H^3 y1 / r
import math
def rhs(r, y, sp):
    H = 1 - r*r
    return (y[1]/(r*H**3), sp*r*r + H**3*y[0]/r, H**3*((y[1]/(r*H**3))**2 + y[0]**2/(r*r))*r)
def grid(rend):
    pts=[1e-4]
    r=1e-4
    while r < rend:
        s = 1-r
        dr = min(2e-4, 0.002*s)
        r = min(r+dr, rend); pts.append(r)
    return pts
def integrate(A, sp, pts, eps_list):
    y=[A*pts[0], A*pts[0], 0.0]
    out={}
    for i in range(len(pts)-1):
        r, dr = pts[i], pts[i+1]-pts[i]
        k1=rhs(r,y,sp); y2=[y[j]+0.5*dr*k1[j] for j in range(3)]
        k2=rhs(r+0.5*dr,y2,sp); y3=[y[j]+0.5*dr*k2[j] for j in range(3)]
        k3=rhs(r+0.5*dr,y3,sp); y4=[y[j]+dr*k3[j] for j in range(3)]
        k4=rhs(r+dr,y4,sp)
        y=[y[j]+dr/6*(k1[j]+2*k2[j]+2*k3[j]+k4[j]) for j in range(3)]
        for e in eps_list:
            if e not in out and 1-pts[i+1] <= e: out[e]=list(y)
    return y, out
rend = 1-1e-6
pts = grid(rend)
eps = [1e-2,1e-3,1e-4,1e-5,1e-6*1.0001]
# superposition: y = yp(A=0,sp=1) + A*yh(A=1,sp=0); but I is quadratic -> solve A first
yp,_ = integrate(0.0,1.0,pts,[]); yh,_ = integrate(1.0,0.0,pts,[])
s = 1-rend
A = (-s - yp[1])/yh[1]
print("A =",A, "y2p,y2h at end", yp[1], yh[1])
y, out = integrate(A,1.0,pts,eps)
for e in sorted(out):
    I = out[e][2]
    print("eps %.0e  8I = %.5f  ln(1/eps) = %.4f  C = %.4f" % (e, 8*I, math.log(1/e), 8*I-math.log(1/e)))
