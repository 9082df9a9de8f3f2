"""The independent oracle: the PUMA 560 as an Orocos KDL chain (PyKDL), built from the model data
file alone (never from puma560's own kinematics), the way tests/support/kdl_chain.cpp builds the
C++ oracle chain: for each joint a fixed segment RotX(alpha_{i-1}) TransX(a_{i-1}) TransZ(d_i),
then a RotZ joint segment carrying link i's inertia (COM and inertia about it, link axes) and
the reflected rotor inertia Jm G^2 as KDL's joint inertia; then a fixed TransZ(l6) tool segment.

KDL conventions (pinned in tests/golden/test_kdl_conventions.cpp): ChainIdSolver_RNE takes
f_ext[i] as the wrench the environment applies ON segment i, in its tip frame; our F_e is the
tool's wrench ON the environment in frame 0, so the tool segment gets -(R_E0 f, R_E0 m)."""

import json
import math

import numpy as np
import PyKDL as kdl


class KdlPuma:
    def __init__(self, model_file, tool_length_m=0.0, rotor_inertia=True):
        data = json.loads(open(model_file).read())
        self.gravity_m_s2 = data["gravity_m_s2"]
        self.chain = kdl.Chain()
        for i, joint in enumerate(data["joints"]):
            dh = joint["dh"]
            alpha = math.radians(dh["alpha_prev_deg"])
            tip = kdl.Frame(kdl.Rotation.RotX(alpha), kdl.Vector(dh["a_prev_m"], 0, 0)) * kdl.Frame(
                kdl.Vector(0, 0, dh["d_m"])
            )
            self.chain.addSegment(kdl.Segment(f"fixed_{i + 1}", kdl.Joint(kdl.Joint.Fixed), tip))
            link, motor = joint["link"], joint["motor"]
            I = link["inertia_com_kg_m2"]
            inertia = kdl.RigidBodyInertia(
                link["mass_kg"],
                kdl.Vector(*link["com_m"]),
                kdl.RotationalInertia(I["xx"], I["yy"], I["zz"], I["xy"], I["xz"], I["yz"]),
            )
            rotor = motor["inertia_kg_m2"] * motor["gear_ratio"] ** 2 if rotor_inertia else 0.0
            self.chain.addSegment(
                kdl.Segment(
                    f"link_{i + 1}",
                    kdl.Joint(f"joint_{i + 1}", kdl.Joint.RotZ, 1, 0, rotor),
                    kdl.Frame.Identity(),
                    inertia,
                )
            )
        self.chain.addSegment(
            kdl.Segment("tool", kdl.Joint(kdl.Joint.Fixed), kdl.Frame(kdl.Vector(0, 0, tool_length_m)))
        )
        g = kdl.Vector(0, 0, -self.gravity_m_s2)
        self.fk_solver = kdl.ChainFkSolverPos_recursive(self.chain)
        self.jac_solver = kdl.ChainJntToJacSolver(self.chain)
        self.id_solver = kdl.ChainIdSolver_RNE(self.chain, g)
        self.dyn = kdl.ChainDynParam(self.chain, g)

    @staticmethod
    def joints(q):
        a = kdl.JntArray(6)
        for i in range(6):
            a[i] = float(q[i])
        return a

    def fk(self, q):
        X = kdl.Frame()
        self.fk_solver.JntToCart(self.joints(q), X)
        T = np.eye(4)
        for r in range(3):
            for c in range(3):
                T[r, c] = X.M[r, c]
            T[r, 3] = X.p[r]
        return T

    def jacobian(self, q):
        """Rows (vx vy vz wx wy wz), reference point the tool origin, base frame."""
        J = kdl.Jacobian(6)
        self.jac_solver.JntToJac(self.joints(q), J)
        return np.array([[J[r, c] for c in range(6)] for r in range(6)])

    def inverse_dynamics(self, q, qd, qdd, wrench=None):
        f_ext = [kdl.Wrench() for _ in range(self.chain.getNrOfSegments())]
        if wrench is not None:
            R_0E = self.fk(q)[:3, :3]
            f = R_0E.T @ np.asarray(wrench[:3])
            m = R_0E.T @ np.asarray(wrench[3:])
            f_ext[-1] = kdl.Wrench(kdl.Vector(*(-f)), kdl.Vector(*(-m)))
        tau = kdl.JntArray(6)
        rc = self.id_solver.CartToJnt(self.joints(q), self.joints(qd), self.joints(qdd), f_ext, tau)
        assert rc == 0, f"KDL ChainIdSolver_RNE failed: {rc}"
        return np.array([tau[i] for i in range(6)])

    def inertia(self, q):
        M = kdl.JntSpaceInertiaMatrix(6)
        self.dyn.JntToMass(self.joints(q), M)
        return np.array([[M[r, c] for c in range(6)] for r in range(6)])

    def coriolis_torque(self, q, qd):
        c = kdl.JntArray(6)
        self.dyn.JntToCoriolis(self.joints(q), self.joints(qd), c)
        return np.array([c[i] for i in range(6)])

    def gravity(self, q):
        g = kdl.JntArray(6)
        self.dyn.JntToGravity(self.joints(q), g)
        return np.array([g[i] for i in range(6)])
