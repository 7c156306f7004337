#!/usr/bin/env python3
"""PySPH (Debian python3-pysph, 1.0b1) as an outside code of hydro-verify.

Reads the harness's IC (SWIFT-layout HDF5: Coordinates, Velocities, Masses, Densities,
InternalEnergies), runs one of PySPH's 1D gas-dynamics schemes on it to t_end, and writes the
final particles in the same layout. Set up as PySPH's own Sod example does
(pysph/examples/gas_dynamics/sod_shocktube.py): the scheme's constructor arguments, mirror
ghosts at both ends (PySPH's DomainManager; the ends of a shock tube stay at rest until t_end),
every h = hdx max(m / rho) at the start (the schemes that adapt h do from there), a fixed step
dt = courant * min(m / rho) / max(sound speed).

  run_pysph.py --scheme tsph|crksph|adke|gsph|mpm|psph --ic IC --out SNAPSHOT
               --t-end T --gamma G [--hdx 1.2] [--courant 0.15]

Prints "steps N" at the end. Exit status 2 for what it does not support (a dimension > 1).
"""
import argparse
import os
import sys
import tempfile

import h5py
import numpy as np


def schemes(gamma):
    """PySPH's schemes with the parameters of its Sod example, by our names."""
    from pysph.sph.scheme import ADKEScheme, GasDScheme, GSPHScheme
    from pysph.sph.gas_dynamics.psph import PSPHScheme
    from pysph.sph.gas_dynamics.tsph import TSPHScheme
    from pysph.sph.wc.crksph import CRKSPHScheme
    f = dict(fluids=["fluid"], dim=1, gamma=gamma)
    return {
        "tsph": lambda: TSPHScheme(solids=[], hfact=None, **f),
        "psph": lambda: PSPHScheme(solids=[], hfact=None, **f),
        "crksph": lambda: CRKSPHScheme(rho0=0, c0=0, nu=0, h0=0, p0=0, cl=3, **f),
        "adke": lambda: ADKEScheme(solids=[], alpha=1, beta=1.0, k=0.3, eps=0.5, g1=0.2,
                                   g2=0.4, **f),
        "mpm": lambda: GasDScheme(solids=[], kernel_factor=None, alpha1=1.0, alpha2=0.1,
                                  beta=2.0, update_alpha1=True, update_alpha2=True, **f),
        "gsph": lambda: GSPHScheme(solids=[], kernel_factor=None, g1=0.2, g2=0.4, rsolver=2,
                                   interpolation=1, monotonicity=1, interface_zero=True,
                                   hybrid=True, blend_alpha=2.0, niter=20, tol=1e-6, **f),
    }


def read_ic(path):
    with h5py.File(path, "r") as f:
        h = f["Header"].attrs
        dim = int(h["Dimension"])
        box = np.atleast_1d(h["BoxSize"]).astype(float)
        p = f["PartType0"]
        ic = {name: p[name][...] for name in ("Coordinates", "Velocities", "Masses",
                                              "Densities", "InternalEnergies")}
        ic["ParticleIDs"] = p["ParticleIDs"][...] if "ParticleIDs" in p else \
            np.arange(len(ic["Masses"]))
    return dim, box, ic


def write_snapshot(path, box, t, pa, gamma):
    local = pa.tag == 0  # PySPH's own particles, not its mirror ghosts
    n = int(local.sum())
    x = np.zeros((n, 3))
    x[:, 0] = pa.x[local]
    v = np.zeros((n, 3))
    v[:, 0] = pa.u[local]
    tmp = path + ".tmp"
    with h5py.File(tmp, "w") as f:
        h = f.create_group("Header")
        h.attrs["BoxSize"] = box
        h.attrs["Time"] = t
        h.attrs["Dimension"] = 1
        h.attrs["NumPart_Total"] = np.array([n, 0, 0, 0, 0, 0], dtype=np.uint32)
        p = f.create_group("PartType0")
        p["Coordinates"] = x
        p["Velocities"] = v
        p["Masses"] = pa.m[local]
        p["Densities"] = pa.rho[local]
        p["InternalEnergies"] = pa.e[local]
        p["Pressures"] = (gamma - 1) * pa.rho[local] * pa.e[local]
        p["SmoothingLengths"] = pa.h[local]
        p["ParticleIDs"] = pa.pid[local].astype(np.int64)
    os.replace(tmp, path)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--scheme", required=True)
    ap.add_argument("--ic", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--t-end", type=float, required=True)
    ap.add_argument("--gamma", type=float, required=True)
    ap.add_argument("--hdx", type=float, default=1.2)
    ap.add_argument("--courant", type=float, default=0.15)
    a = ap.parse_args()
    known = schemes(a.gamma)
    if a.scheme not in known:
        print(f"run_pysph.py: unknown scheme '{a.scheme}' (known: {', '.join(known)})")
        return 2
    dim, box, ic = read_ic(a.ic)
    if dim != 1:
        print(f"run_pysph.py: {a.ic}: dimension {dim}; this adaptor runs PySPH's 1D schemes")
        return 2

    from pysph.base.nnps import DomainManager
    from pysph.base.utils import get_particle_array as gpa
    from pysph.solver.application import Application

    m, rho, e = ic["Masses"], ic["Densities"], ic["InternalEnergies"]
    dx = m / rho
    p = (a.gamma - 1) * rho * e
    cs = np.sqrt(a.gamma * p / rho)
    dt = a.courant * dx.min() / cs.max()
    hdx = a.hdx

    class Run(Application):
        def create_particles(self):
            h = np.full_like(m, hdx * dx.max())
            fluid = gpa(name="fluid", x=ic["Coordinates"][:, 0], u=ic["Velocities"][:, 0],
                        m=m, rho=rho, e=e, p=p, h=h, h0=h.copy(), wij=np.ones_like(m))
            fluid.add_property("pid")
            fluid.pid[:] = ic["ParticleIDs"]
            self.scheme.setup_properties([fluid])
            return [fluid]

        def create_domain(self):
            return DomainManager(xmin=0.0, xmax=float(box[0]), mirror_in_x=True, n_layers=2)

        def create_scheme(self):
            return known[a.scheme]()

        def configure_scheme(self):
            s = self.scheme
            if a.scheme in ("gsph", "mpm"):
                s.configure(kernel_factor=hdx)
            elif a.scheme in ("psph", "tsph"):
                s.configure(hfact=hdx)
            s.configure_solver(tf=a.t_end, dt=dt, adaptive_timestep=False)

    with tempfile.TemporaryDirectory() as scratch:
        app = Run(fname="pysph", output_dir=scratch)
        app.run(["--disable-output", "-q", "-d", scratch])
        fluid = [pa for pa in app.particles if pa.name == "fluid"][0]
        write_snapshot(a.out, box, app.solver.t, fluid, a.gamma)
        print(f"steps {app.solver.count}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
