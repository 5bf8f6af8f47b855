"""matplotlib helpers for actpoly's regions and force polytopes."""
import numpy as np

_REGION_COLOURS = {"support": "tab:blue", "actuation": "tab:gray", "feasible": "tab:green"}


def regions(ax, regions, feet=None, com=None):
    """Draws CoM regions on a 2-D axes, the feet and the CoM.

    Parameters
    ----------
    ax : matplotlib Axes
        Where to draw.
    regions : dict
        {label: region}, a region an actpoly.Region or a "*_region" entry of
        analyze_scenario's result; a label starting with "support",
        "actuation" or "feasible" takes that region's colour.
    feet : (2, n) or (n, 2) array, optional
        Foot positions (x, y), m.
    com : (2,) array, optional
        The CoM (x, y), m.

    Returns
    -------
    matplotlib Axes
        ax.
    """
    for name, region in regions.items():
        vertices = np.asarray(region["vertices"] if isinstance(region, dict) else region.vertices, dtype=float)
        if vertices.size == 0:
            continue
        if vertices.shape[0] == 2 and vertices.shape[1] != 2:
            vertices = vertices.T
        closed = np.vstack([vertices, vertices[:1]])
        colour = _REGION_COLOURS.get(name.split()[0].replace("_region", ""), None)
        ax.fill(closed[:, 0], closed[:, 1], alpha=0.25, color=colour, label=name)
        ax.plot(closed[:, 0], closed[:, 1], color=colour)
    if feet is not None:
        feet = np.asarray(feet, dtype=float)
        if feet.shape[0] == 2 and feet.shape[1] != 2:
            feet = feet.T
        ax.plot(feet[:, 0], feet[:, 1], "ks", label="feet")
    if com is not None:
        ax.plot([com[0]], [com[1]], "r*", markersize=12, label="CoM")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_aspect("equal")
    ax.grid(True)
    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0))
    return ax


def force_polytope(ax, conversion, cone_edges=None, cone_length=None, colour="tab:green"):
    """Draws a leg's force polytope on a 3-D axes (N).

    Each facet as a translucent polygon, its vertices ordered around the
    facet's centroid, with the friction cone's edge rays when given.

    Parameters
    ----------
    ax : matplotlib 3-D Axes
        Where to draw (projection="3d").
    conversion : Conversion
        A 3-D force set with its vertices (`Stance.feasible_forces`,
        `Stance.actuation`, `actuation_polytope`).
    cone_edges : (3, k) array, optional
        The friction pyramid's unit edges (`Stance.cone_edges`).
    cone_length : float, optional
        Length of the drawn edges, N (default: the polytope's extent).
    colour : str, default "tab:green"
        The facets' colour.

    Returns
    -------
    matplotlib Axes
        ax.
    """
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    vertices = np.asarray(conversion.v_rep.vertices, dtype=float)
    normals = np.asarray(conversion.h_rep.A, dtype=float)
    polygons = []
    for row, members in enumerate(conversion.facet_vertices):
        points = vertices[:, members].T
        centre = points.mean(axis=0)
        normal = normals[row]
        u = np.cross(normal, [1.0, 0.0, 0.0] if abs(normal[0]) < 0.9 else [0.0, 1.0, 0.0])
        u /= np.linalg.norm(u)
        v = np.cross(normal, u)
        angles = np.arctan2((points - centre) @ v, (points - centre) @ u)
        polygons.append(points[np.argsort(angles)])
    ax.add_collection3d(Poly3DCollection(polygons, alpha=0.3, facecolor=colour, edgecolor="k", linewidths=0.5))
    ax.scatter(vertices[0], vertices[1], vertices[2], color=colour, s=8)
    if cone_edges is not None:
        edges = np.asarray(cone_edges, dtype=float)
        length = cone_length or float(np.abs(vertices).max())
        for j in range(edges.shape[1]):
            ax.plot([0, length * edges[0, j]], [0, length * edges[1, j]], [0, length * edges[2, j]], color="tab:blue")
    span = float(np.abs(vertices).max())
    ax.set_xlim(-span, span)
    ax.set_ylim(-span, span)
    ax.set_zlim(-span, span)
    ax.set_xlabel("fx [N]")
    ax.set_ylabel("fy [N]")
    ax.set_zlabel("fz [N]")
    return ax
