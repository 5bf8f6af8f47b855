"""Jupyter's rich display: regions and 3-D force polytopes show a small SVG
of themselves, drawn by the library's cairo plots."""
import os
import tempfile


def _svg(draw):
    """The SVG text that draw(path) writes."""
    with tempfile.TemporaryDirectory() as directory:
        path = os.path.join(directory, "figure.svg")
        draw(path)
        with open(path, encoding="utf-8") as file:
            return file.read()


def install(region_type, conversion_type):
    """Gives the extension's Region and Conversion a `_repr_svg_`."""
    from ._actpoly import plot_force_polytope, plot_regions

    def region_svg(region):
        if region.status != "ok":
            return None
        return _svg(lambda path: plot_regions(path, {"region": region}, title=f"area {region.area:.4g} m^2"))

    def polytope_svg(conversion):
        if conversion.v_rep is None or conversion.v_rep.ambient_dimension != 3 or not conversion.succeeded:
            return None
        return _svg(lambda path: plot_force_polytope(path, conversion))

    region_type._repr_svg_ = region_svg
    conversion_type._repr_svg_ = polytope_svg
