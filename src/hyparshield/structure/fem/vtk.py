"""VTK output of a FEM result (.vtu for ParaView), written atomically via meshio."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from hyparshield.errors import InputError
from hyparshield.structure.fem.result import FemResult, model_label


def _von_mises(s: np.ndarray) -> np.ndarray:
    xx, yy, zz, xy, yz, xz = s.T
    return np.sqrt(0.5 * ((xx - yy) ** 2 + (yy - zz) ** 2 + (zz - xx) ** 2) + 3.0 * (xy**2 + yz**2 + xz**2))


def vtk_arrays(result: FemResult, full: bool = True) -> dict[str, np.ndarray]:
    """Points (m), hexahedra, displacement (m), stress (Pa) and moments of the half or full panel.

    With ``full`` the half model is mirrored about y = 0 (spine nodes shared,
    the y displacement and the σxy, σyz stresses change sign).
    """
    mesh = result.mesh
    pts, hexes, disp, stress = mesh.nodes, mesh.bricks, result.displacement, result.stress
    mu = mv = None
    if result.moments is not None:
        L = mesh.layers
        mu = np.repeat(result.moments.mu.ravel(), L)  # bricks are ordered (i, j, k), k fastest
        mv = np.repeat(result.moments.mv.ravel(), L)
    if full:
        i = mesh.grid(np.arange(len(pts)))  # (ni, nj, nk) node ids
        on_spine = np.zeros(len(pts), bool)
        on_spine[i[0].ravel()] = True
        new_id = np.where(on_spine, np.arange(len(pts)), -1)
        off = np.flatnonzero(~on_spine)
        new_id[off] = len(pts) + np.arange(off.size)
        flip = np.array([1.0, -1.0, 1.0])
        pts = np.vstack([pts, pts[off] * flip])
        disp = np.vstack([disp, disp[off] * flip])
        mirrored = new_id[hexes][:, [1, 0, 3, 2, 5, 4, 7, 6]]  # reflection reverses the orientation
        hexes = np.vstack([hexes, mirrored])
        stress = np.vstack([stress, stress * np.array([1, 1, 1, -1, -1, 1.0])])
        if mu is not None:
            mu, mv = np.concatenate([mu, mu]), np.concatenate([mv, mv])
    out = {"points": pts, "hexahedra": hexes, "displacement": disp, "stress": stress,
           "von_mises": _von_mises(stress)}
    if mu is not None:
        out.update({"Mu": mu, "Mv": mv})
    return out


#: the six stress components, written one by one beside the 6-component ``stress`` array (Pa)
STRESS_NAMES = ("sigma_xx", "sigma_yy", "sigma_zz", "sigma_xy", "sigma_yz", "sigma_xz")


def write_vtk(result: FemResult, path: str | Path, full: bool = True) -> Path:
    """Write the mesh with point data ``displacement`` (m) and cell data ``stress`` (Pa, σxx σyy σzz
    σxy σyz σxz), the same six as ``sigma_xx`` … ``sigma_xz``, ``von_mises`` (Pa) and, with layers > 1,
    ``Mu``, ``Mv`` (N·m/m) to a .vtu file, named by the model that made it (an XML comment, :func:`model_label`)."""
    import meshio

    from hyparshield._io import atomic_path

    path = Path(path)
    if path.suffix.lower() != ".vtu":
        raise InputError(f"VTK file {str(path)!r}: the extension must be .vtu")
    a = vtk_arrays(result, full)
    cell_data = {"stress": [a["stress"]], "von_mises": [a["von_mises"]]}
    for c, name in enumerate(STRESS_NAMES):  # each component by name, as ParaView users look for them
        cell_data[name] = [a["stress"][:, c]]
    if "Mu" in a:
        cell_data.update({"Mu": [a["Mu"]], "Mv": [a["Mv"]]})
    mesh = meshio.Mesh(a["points"], [("hexahedron", a["hexahedra"])], point_data={"displacement": a["displacement"]},
                       cell_data=cell_data)
    with atomic_path(path) as tmp:
        meshio.write(tmp, mesh, file_format="vtu")
        _name_model(Path(tmp), model_label(result))
    return path


def _name_model(path: Path, label: str) -> None:
    """Put the model's label in the .vtu file as an XML comment before its root element (ParaView ignores it;
    a reader of the file sees which model made it)."""
    text = path.read_bytes()
    at = text.find(b"<VTKFile")
    safe = label.replace("--", "- -")
    comment = f"<!-- hyparshield FEM model: {safe} -->\n".encode()
    path.write_bytes(text[:at] + comment + text[at:])
