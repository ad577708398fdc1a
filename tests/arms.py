"""Random serial arms for property tests (seeded by the caller's generator)."""
from __future__ import annotations

import numpy as np

from raums_gui.model.components import DH, Inertia, Joint, Link, Manipulator, Pose


def random_inertia(rng) -> Inertia:
    """A physically valid inertia tensor (principal moments obey the triangle inequality)."""
    a, b, c = rng.uniform(0.05, 0.4, size=3)
    m = 1.0
    principal = m / 5 * np.array([b * b + c * c, a * a + c * c, a * a + b * b])
    q, _ = np.linalg.qr(rng.normal(size=(3, 3)))
    return Inertia.from_matrix(q @ np.diag(principal) @ q.T)


def random_joint(rng, style: str, kind: str) -> Joint:
    if style == "urdf":
        return Joint(type=kind, dh=None, origin=Pose(tuple(rng.normal(scale=0.3, size=3)), tuple(rng.uniform(-np.pi, np.pi, 3))),
                     axis=tuple(rng.normal(size=3)))
    a, d = rng.normal(scale=0.4, size=2)
    return Joint(type=kind, dh=DH(a=a, alpha=rng.uniform(-np.pi, np.pi), d=d, theta=rng.uniform(-np.pi, np.pi)))


def random_arm(rng, n: int, style: str = "standard", prismatic_share: float = 0.3) -> Manipulator:
    """An n-joint arm; style "standard", "modified" (DH) or "urdf" (origin + axis), or "mixed"
    (each joint picks DH or URDF-style at random, DH read in the standard convention)."""
    links = []
    for i in range(n):
        kind = "prismatic" if rng.random() < prismatic_share else "revolute"
        joint_style = style if style != "mixed" else ("urdf" if rng.random() < 0.5 else "standard")
        links.append(Link(
            name=f"link{i + 1}",
            joint=random_joint(rng, joint_style, kind),
            mass=float(rng.uniform(0.5, 5.0)),
            com=tuple(rng.normal(scale=0.2, size=3)),
            inertia=random_inertia(rng),
        ))
    return Manipulator(
        name=f"random {style} {n}",
        base=Pose(tuple(rng.normal(scale=0.2, size=3)), tuple(rng.uniform(-0.5, 0.5, 3))),
        dh_convention="modified" if style == "modified" else "standard",
        links=links,
    )


def random_state(rng, n: int, samples: int | None = None):
    shape = (n,) if samples is None else (samples, n)
    return rng.uniform(-np.pi, np.pi, shape), rng.normal(size=shape), rng.normal(size=shape)


def planar_2r(m1=2.0, m2=1.5, l1=1.0, l2=0.8):
    """Planar 2R arm, z axes horizontal (gravity along -y of the base), uniform-rod-like links."""
    from raums_gui.model.components import Inertia as I

    def link(name, a, m):
        return Link(name=name, joint=Joint(type="revolute", dh=DH(a=a)), mass=m, com=(-a / 2, 0.0, 0.0),
                    inertia=I(ixx=1e-3, iyy=m * a * a / 12, izz=m * a * a / 12))

    return Manipulator(name="planar 2R", links=[link("upper", l1, m1), link("fore", l2, m2)])


def standing_links() -> list:
    """Three DH links standing straight up the z axis at q = 0: the shoulder 0.4 m, then the
    upper arm 0.4 m and the forearm 0.3 m (1.1 m tall)."""
    import math

    return [
        Link(name="shoulder", joint=Joint(dh=DH(d=0.4, alpha=math.pi / 2)), mass=3.0, com=(0, -0.2, 0),
             inertia=Inertia(0.05, 0.05, 0.01)),
        Link(name="upper", joint=Joint(dh=DH(a=0.4, theta=math.pi / 2)), mass=2.0, com=(-0.2, 0, 0),
             inertia=Inertia(0.01, 0.03, 0.03)),
        Link(name="fore", joint=Joint(dh=DH(a=0.3)), mass=1.0, com=(-0.15, 0, 0), inertia=Inertia(0.005, 0.01, 0.01)),
    ]


def scene_of(arm, motion=None, simulation=None, gravity=(0.0, -9.81, 0.0), loads=()):
    from raums_gui.model.components import Scene

    return Scene(name=arm.name, gravity=gravity, manipulator=arm, loads=list(loads), motion=motion, simulation=simulation)
