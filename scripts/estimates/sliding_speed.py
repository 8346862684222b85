#!/usr/bin/env python3
# docs/sliding-speed-estimate.md: every number of its tables. Ca/(Bo sin alpha) of a steadily sliding
# drop from the contact-line (Huh-Scriven/Cox) and thin-drop bulk drag, with and without a laminar
# wall boundary layer (Sakiadis), for our drops (model units: h = 1, rho 39.2, sigma 0.2505, mu 0.03)
# and the paper's. Standard library only. The measured values it prints beside the estimates are
# copied from the committed reports (physics version 7), not read from them.
import math
pi=math.pi
CB=0.594   # thin-drop bulk constant from lub.py
def cap(R,thdeg):
    t=math.radians(thdeg); c=math.cos(t)
    f=(1-c)**2*(2+c)/4
    Rc=R*f**(-1/3); a=Rc*math.sin(t) if thdeg<=90 else Rc*math.sin(t)  # base radius = Rc sin(theta) always
    H=Rc*(1-c); V13=(4*pi/3)**(1/3)*R
    return Rc,a,H,V13
def F(thdeg):
    t=math.radians(thdeg); return 2*math.sin(t)**2/(t-math.sin(t)*math.cos(t))
def K(R,th,eps,cb=CB):
    Rc,a,H,V13=cap(R,th); l=math.log(a/eps)
    G=pi*a*F(th)*(l+cb)
    return V13/G, a, l
print("geometry (R=1): theta, Rc, a, H, V^1/3/a, F, 3/theta")
for th in [25,51,60,75,79.5,111.5,148]:
    Rc,a,H,V13=cap(1,th); print(th, round(Rc,3), round(a,3), round(H,3), round(V13/a,3), round(F(th),3), round(3/math.radians(th),3))
D=39.2**(-1/3)
print("Delta",D)
print("\n(a) ours R=2h")
for th in [25,75,79.5,148]:
    for eps in [D,1.0]:
        k,a,l=K(2,th,eps); k0,_,_=K(2,th,eps,0.0)
        print("th=%5.1f eps=%.3f a=%.2f ln(a/eps)=%.2f  K=%.4f (CL only %.4f)"%(th,eps,a,l,k,k0))
print("\nresolution trend 75 deg")
meas={1.5:0.0221,2:0.0208,2.5:0.0189,3:0.0175,4:0.0159}
for R in [1.5,2,2.5,3,4,6,10,100]:
    s=""
    for eps in [D,1.0]:
        k,a,l=K(R,75,eps); s+=" eps=%.2f K=%.4f"%(eps,k)
    Rc,a,H,V13=cap(R,75)
    if R in meas:
        Km=meas[R]; G=V13/Km; leff=G/(pi*a*F(75)); s+="  meas %.4f  G_meas=%.0f  l_eff=%.2f  l_eff-ln(a)=%.2f"%(Km,G,leff,leff-math.log(a))
    print("R=%5.1f a=%.2f"%(R,a)+s)
print("\ntheta dependence at R=2h (Bo=0.28, alpha=60: measured)")
data={148.96:0.1141,111.54:0.0470,79.45:0.0244,50.94:0.0128}
for th,Km in data.items():
    Rc,a,H,V13=cap(2,th); g=V13/(pi*a*F(th)); leff=g/Km
    print("th=%.1f a=%.2f g=V13/(pi a F)=%.3f  K_meas=%.4f  l_eff=%.2f ; K(eps=D)=%.4f K(eps=1)=%.4f"%(th,a,g,Km,leff,K(2,th,D)[0],K(2,th,1)[0]))
print("\n(b) paper, h=0.357 mm; R=1.77 and 5.85 h")
hmm=0.357e-3
for th in [60,25]:
    for R in [1.77,5.85]:
        s=""
        for eps,name in [(D,'Delta'),(1.0,'h'),(1e-9/hmm,'1nm')]:
            k,a,l=K(R,th,eps); s+="  %s: l=%.2f K=%.4f"%(name,l,k)
        print("th=%d R=%.2f a=%.2f"%(th,R,cap(R,th)[1])+s)
# paper's K from its max velocities
hu=0.357e-3; g_m=0.0001139; tu=math.sqrt(g_m*hu/9.81); U=hu/tu
print("\nvelocity unit m/s",U)
for vcm,th in [(21,60),(3.2,25)]:
    v=vcm/100/U; Ca=0.03*v/0.25; print(th, "v_model=%.4f Ca=%.5f K(Bo sin a=1.5)=%.5f"%(v,Ca,Ca/1.5))
# Re, We, viscous length for ours and paper
for name,v,R in [("ours R=2",0.150,2),("ours R=4",0.115,4),("paper R=5.85",0.0379,5.85)]:
    V13=(4*pi/3)**(1/3)*R; nu=0.03/39.2
    print(name,"Re_V=%.0f  Re_h=%.0f We_R=%.2f  l_nu=%.4f h  BL delta~a/sqrt(Re_a)=%.3f"%(v*V13/nu, v/nu, 39.2*v*v*R/0.25, nu/v, cap(R,75)[1]/math.sqrt(v*cap(R,75)[1]/nu)))

print("\n=== with a Sakiadis-type wall boundary layer, self-consistent ===")
nu=0.03/39.2
def Kbl(R,th,eps,bosin,sigma=0.25,kbl=2.195,cb=CB):
    Rc,a,H,V13=cap(R,th); Gcl=pi*a*F(th)*(math.log(a/eps)+cb)
    K=V13/Gcl
    for _ in range(200):
        v=K*bosin*sigma/0.03; Re=v*a/nu
        K=V13/(Gcl+kbl*a*math.sqrt(Re))
    v=K*bosin*sigma/0.03; Re=v*a/nu
    return K, Gcl, kbl*a*math.sqrt(Re), Re, v
for label,R,th,bs,sig in [("ours R=2 75",2,75,0.866,0.2505),("ours R=4 75",4,75,0.866,0.2505),("ours R=2 79.5 Bo.28",2,79.5,0.28*0.866,0.2505),
                          ("ours R=2 51 Bo.28",2,50.9,0.28*0.866,0.2505),("ours R=2 51 Bo1.5",2,50.9,1.5*0.866,0.2505),("ours R=2 25",2,25,0.866,0.2505),
                          ("paper 60 R5.85",5.85,60,1.5,0.25),("paper 25 R5.85",5.85,25,1.5,0.25)]:
    for eps,name in [(D,'Delta'),(1.0,'h'),(1e-9/0.357e-3,'1nm')]:
        for kb in [2.195, 1.0]:
            K_,Gcl,Gbl,Re,v=Kbl(R,th,eps,bs,sig,kb)
            print("%-22s eps=%-5s kBL=%.2f  K=%.4f  Gcl=%.0f Gbl=%.0f Re_a=%.0f v=%.4f"%(label,name,kb,K_,Gcl,Gbl,Re,v))
# measured G and area-drag delta
print("\nmeasured G=V13/K and delta_w = pi a^2/G (static cap a)")
for R,th,Km,v in [(1.5,75.1,0.0221,0.160),(2,79.5,0.0208,0.150),(2.5,79.7,0.0189,0.136),(3,78.9,0.0175,0.126),(4,81.1,0.0159,0.115)]:
    Rc,a,H,V13=cap(R,th); G=V13/Km; print(R, "a=%.2f G=%.0f delta_w=%.3f  a/sqrt(Re_a)=%.3f  Sakiadis G_BL=%.0f"%(a,G,pi*a*a/G, a/math.sqrt(v*a/nu), 2.195*a*math.sqrt(v*a/nu)))

print("\n=== mu scan, ours R=2, 75 deg, Bo=1, alpha=60, eps=Delta..h, kBL 2.195 / 1 ===")
def Kmu(R,th,eps,bosin,mu,kbl,sigma=0.2505,cb=CB):
    Rc,a,H,V13=cap(R,th); Gcl=pi*a*F(th)*(math.log(a/eps)+cb); nu=mu/39.2
    K=V13/Gcl
    for _ in range(300):
        v=K*bosin*sigma/mu; K=V13/(Gcl+kbl*a*math.sqrt(v*a/nu))
    return K, K*bosin*sigma/mu*a/nu
for mu in [0.01,0.03,0.1,0.3,1.0,3.0]:
    out=[]
    for eps in [D,1.0]:
        for kb in [2.195,1.0]:
            k,Re=Kmu(2,75,eps,0.866,mu,kb); out.append("%.4f(Re_a %.0f)"%(k,Re))
    print("mu=%.2f  "%mu+"  ".join(out), " Stokes-only: %.4f..%.4f"%(K(2,75,D)[0],K(2,75,1.0)[0]))

print("\n=== Stokes-only vs quick-demo (mu=0.3, R=1.5) ===")
for th,Km in [(105.8,0.063),(50.9,0.019)]:
    for eps in [D,1.0]:
        k,a,l=K(1.5,th,eps); k0,_,_=K(1.5,th,eps,0.0)
        Rc,a,H,V13=cap(1.5,th); leff=V13/(Km*pi*a*F(th))
        print("th=%.1f eps=%.2f a=%.2f  K_Stokes=%.4f (CL only %.4f)  meas %.4f  ratio th/meas=%.2f  l_eff=%.2f"%(th,eps,a,k,k0,Km,k/Km,leff))
    for mu,kb in [(0.3,2.195),(0.3,1.0)]:
        for eps in [D,1.0]:
            k,Re=Kmu(1.5,th,eps,0.866*1.0,mu,kb); print("   with BL mu=0.3 kBL=%.2f eps=%.2f: K=%.4f Re_a=%.1f"%(kb,eps,k,Re))

print("\n=== large angles with BL, R=2, mu=0.03 ===")
for th,bs in [(148,0.28*0.866),(148,0.866),(111.5,0.28*0.866),(111.5,0.866)]:
    for eps in [D,1.0]:
        for kb in [2.195,1.0]:
            k,Gcl,Gbl,Re,v=Kbl(2,th,eps,bs,0.2505,kb); print("th=%.1f Bo sin=%.2f eps=%.2f kBL=%.2f K=%.4f Re_a=%.0f v=%.3f Gcl=%.1f Gbl=%.1f"%(th,bs,eps,kb,k,Re,v,Gcl,Gbl))

print("\n=== resolution series with BL (75/79.5 deg cap, Bo=1, alpha=60, mu=0.03) ===")
for R,Km in [(1.5,0.0221),(2,0.0208),(2.5,0.0189),(3,0.0175),(4,0.0159)]:
    s=""
    for eps in [D,1.0]:
        for kb in [2.195,1.0]:
            k,Gcl,Gbl,Re,v=Kbl(R,75,eps,0.866,0.2505,kb); s+=" %.4f"%k
    print("R=%.1f meas=%.4f  pred(eps=D,k=2.2 | D,1 | h,2.2 | h,1):%s   Oh=%.4f"%(R,Km,s,0.03/math.sqrt(39.2*0.2505*R)))
print("paper-like fixed-Oh check: Oh at R=5.85 with mu=.03:", 0.03/math.sqrt(39.2*0.25*5.85))
