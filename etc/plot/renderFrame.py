"""Pictures of one time folder, drawn off screen with VTK (run by etc/plot/renderFrame).

    python3 renderFrame.py CASE TIME OUTDIR WIDTH HEIGHT

Reads CASE/TIME/particles.vtp and, where present, CASE/TIME/contacts.vtp, and writes into OUTDIR:
  velocity.png     the grains as spheres of their radius, coloured by |v| / sqrt(g <d>)
  compressive.png  the contacts with normalForce > 0 as tubes whose radius follows the force
  tensile.png      the pairs with normalForce < 0 (pulled together by their liquid bridges), the same way
Forces are shown in units of <m> g and velocities in sqrt(g <d>) (docs/physics.md, "Decisions"),
<d> and <m> the number means over the mobile grains. The scene is tilted by the inclination of
constant/gravity, so the base lies on the incline and the flow runs down to the right, as in
the paper's Fig. 4. Exit status: 0 done, 1 bad input (one line on stderr).
"""

import math
import os
import re
import sys

import vtk

SPHERE_RESOLUTION = 16
TUBE_SIDES = 10


def fail(message):
    sys.stderr.write("renderFrame: " + message + "\n")
    sys.exit(1)


def dictionary_value(path, keyword, fallback):
    """The number of a top-level `keyword value;` entry of an OpenFOAM dictionary, else fallback."""
    try:
        with open(path) as f:
            text = re.sub(r"/\*.*?\*/", " ", f.read(), flags=re.S)
    except OSError:
        return fallback
    text = re.sub(r"//[^\n]*", " ", text)
    match = re.search(r"(?:^|[;{}\s])" + keyword + r"\s+([-+0-9.eE]+)\s*;", text)
    return float(match.group(1)) if match else fallback


def read_polydata(path, may_be_empty=False):
    reader = vtk.vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    data = reader.GetOutput()
    if data is None or (data.GetNumberOfPoints() == 0 and not may_be_empty):
        fail(path + ": no points")
    return data


def array(attributes, name, path):
    values = attributes.GetArray(name)
    if values is None:
        fail(path + ": no array '" + name + "'")
    return values


class Units:
    """<d>, <m> of the mobile grains and the velocity and force units built from them."""

    def __init__(self, particles, case):
        radius = particles.GetPointData().GetArray("radius")
        fixed = particles.GetPointData().GetArray("fixed")
        rho = dictionary_value(os.path.join(case, "constant", "granularProperties"), "rho", 2600.0)
        self.g = dictionary_value(os.path.join(case, "constant", "gravity"), "g", 9.81)
        self.inclination = dictionary_value(os.path.join(case, "constant", "gravity"), "inclination", 0.0)
        diameters = [2.0 * radius.GetValue(i) for i in range(particles.GetNumberOfPoints())
                     if fixed is None or fixed.GetValue(i) == 0]
        if not diameters:
            diameters = [2.0 * radius.GetValue(i) for i in range(particles.GetNumberOfPoints())]
        self.mean_diameter = sum(diameters) / len(diameters)
        self.min_diameter = min(diameters)
        mean_mass = rho * math.pi / 6.0 * sum(d ** 3 for d in diameters) / len(diameters)
        # Without gravity (a collision test) the pictures keep SI units.
        self.force = mean_mass * self.g if self.g > 0 else 1.0
        self.velocity = math.sqrt(self.g * self.mean_diameter) if self.g > 0 else 1.0
        self.velocity_label = "|v| / sqrt(g <d>)" if self.g > 0 else "|v| [m/s]"
        self.force_label = "|f_n| / <m> g" if self.g > 0 else "|f_n| [N]"
        self.force_unit = "<m> g" if self.g > 0 else "N"


def lookup_table(colours, low, high):
    """A colour map through the given (r, g, b) stops, over [low, high]."""
    table = vtk.vtkColorTransferFunction()
    for i, rgb in enumerate(colours):
        table.AddRGBPoint(low + (high - low) * i / (len(colours) - 1), *rgb)
    return table


VELOCITY_COLOURS = [(0.23, 0.30, 0.75), (0.55, 0.69, 1.0), (0.87, 0.87, 0.87), (0.96, 0.60, 0.48), (0.71, 0.02, 0.15)]
COMPRESSIVE_COLOURS = [(0.99, 0.85, 0.55), (0.94, 0.40, 0.15), (0.50, 0.0, 0.0)]
TENSILE_COLOURS = [(0.70, 0.88, 0.95), (0.20, 0.50, 0.80), (0.03, 0.12, 0.40)]


def scalar_bar(table):
    """A horizontal colour bar at the bottom centre (its title is a caption of its own: see bar_title)."""
    bar = vtk.vtkScalarBarActor()
    bar.SetLookupTable(table)
    bar.SetTitle(" ")
    bar.SetNumberOfLabels(5)
    bar.SetLabelFormat("%.3g")
    bar.SetOrientationToHorizontal()
    bar.SetPosition(0.25, 0.05)
    bar.SetWidth(0.5)
    bar.SetHeight(0.9)
    bar.SetBarRatio(0.4)
    for text in (bar.GetTitleTextProperty(), bar.GetLabelTextProperty()):
        text.SetColor(0.1, 0.1, 0.1)
        text.SetFontFamilyToArial()
        text.ShadowOff()
        text.ItalicOff()
    bar.GetLabelTextProperty().SetFontSize(15)
    bar.UnconstrainedFontSizeOn()
    return bar


def caption(text, position=(0.015, 0.93), size=16):
    actor = vtk.vtkTextActor()
    actor.SetInput(text)
    actor.GetTextProperty().SetFontSize(size)
    actor.GetTextProperty().SetColor(0.1, 0.1, 0.1)
    actor.GetTextProperty().SetFontFamilyToArial()
    actor.GetPositionCoordinate().SetCoordinateSystemToNormalizedViewport()
    actor.SetPosition(*position)
    return actor


def spheres(particles, scalars, table, opacity=1.0, colour=None):
    """Glyphs of the grains, scaled by their radius, coloured by `scalars` through `table`."""
    source = vtk.vtkSphereSource()
    source.SetRadius(1.0)
    source.SetThetaResolution(SPHERE_RESOLUTION)
    source.SetPhiResolution(SPHERE_RESOLUTION)
    data = vtk.vtkPolyData()
    data.SetPoints(particles.GetPoints())
    radius = vtk.vtkDoubleArray()
    radius.DeepCopy(particles.GetPointData().GetArray("radius"))
    radius.SetName("scale")
    data.GetPointData().AddArray(radius)
    if scalars is not None:
        data.GetPointData().AddArray(scalars)
    glyph = vtk.vtkGlyph3D()
    glyph.SetInputData(data)
    glyph.SetSourceConnection(source.GetOutputPort())
    glyph.SetScaleModeToScaleByScalar()
    glyph.SetScaleFactor(1.0)
    glyph.SetInputArrayToProcess(0, 0, 0, vtk.vtkDataObject.FIELD_ASSOCIATION_POINTS, "scale")
    glyph.SetColorModeToColorByScalar()
    glyph.OrientOff()
    mapper = vtk.vtkPolyDataMapper()
    mapper.SetInputConnection(glyph.GetOutputPort())
    if scalars is not None:
        mapper.SetLookupTable(table)
        mapper.SetScalarModeToUsePointFieldData()
        mapper.SelectColorArray(scalars.GetName())
        mapper.ScalarVisibilityOn()
    else:
        mapper.ScalarVisibilityOff()
    actor = vtk.vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().SetOpacity(opacity)
    if colour is not None:
        actor.GetProperty().SetColor(*colour)
    actor.GetProperty().SetSpecular(0.25)
    actor.GetProperty().SetSpecularPower(20)
    return actor


def subset(particles, keep):
    """The grains for which keep(i) holds, with their radius."""
    points = vtk.vtkPoints()
    radius = vtk.vtkDoubleArray()
    radius.SetName("radius")
    source_radius = particles.GetPointData().GetArray("radius")
    for i in range(particles.GetNumberOfPoints()):
        if keep(i):
            points.InsertNextPoint(particles.GetPoint(i))
            radius.InsertNextValue(source_radius.GetValue(i))
    data = vtk.vtkPolyData()
    data.SetPoints(points)
    data.GetPointData().AddArray(radius)
    return data


def force_network(contacts, sign, units, max_radius):
    """Tubes along the contact lines of one sign of normalForce (sign > 0 compressive, < 0
    tensile): radius proportional to |f_n| up to the 98th percentile of the network's forces
    (the strongest 2 % at the widest), coloured by |f_n| / <m> g."""
    normal = contacts.GetCellData().GetArray("normalForce")
    lines = contacts.GetLines()
    ids = vtk.vtkIdList()
    chosen = []
    lines.InitTraversal()
    for cell in range(contacts.GetNumberOfCells()):
        contacts.GetCellPoints(cell, ids)
        f = normal.GetValue(cell)
        if ids.GetNumberOfIds() == 2 and f * sign > 0:
            chosen.append((abs(f) / units.force, ids.GetId(0), ids.GetId(1)))
    if not chosen:
        return None, 0.0, 0, 0.0
    magnitudes = sorted(c[0] for c in chosen)
    reference = magnitudes[min(len(magnitudes) - 1, int(0.98 * len(magnitudes)))] or magnitudes[-1]
    points = vtk.vtkPoints()
    cells = vtk.vtkCellArray()
    width = vtk.vtkDoubleArray()
    width.SetName("width")
    force = vtk.vtkDoubleArray()
    force.SetName("force")
    for f, a, b in sorted(chosen):  # weakest first, so the strong chains are drawn over them
        cells.InsertNextCell(2)
        for end in (a, b):
            cells.InsertCellPoint(points.InsertNextPoint(contacts.GetPoint(end)))
            w = max_radius * min(1.0, f / reference)
            width.InsertNextValue(max(w, 0.04 * max_radius))
            force.InsertNextValue(f)
    data = vtk.vtkPolyData()
    data.SetPoints(points)
    data.SetLines(cells)
    data.GetPointData().AddArray(width)
    data.GetPointData().AddArray(force)
    data.GetPointData().SetActiveScalars("width")
    tubes = vtk.vtkTubeFilter()
    tubes.SetInputData(data)
    tubes.SetNumberOfSides(TUBE_SIDES)
    tubes.SetVaryRadiusToVaryRadiusByAbsoluteScalar()
    tubes.CappingOn()
    return tubes, magnitudes[-1], len(chosen), reference


class Picture:
    """One off-screen render window with the case's camera."""

    def __init__(self, width, height, bounds, inclination):
        self.window = vtk.vtkRenderWindow()
        self.window.SetOffScreenRendering(1)
        self.window.SetSize(width, height)
        self.window.SetMultiSamples(8)
        # Three strips: the caption at the top, the scene, the colour bar at the bottom.
        self.renderer = vtk.vtkRenderer()
        self.renderer.SetViewport(0.0, 0.12, 1.0, 0.93)
        self.renderer.SetBackground(0.97, 0.97, 0.98)
        self.renderer.SetBackground2(0.84, 0.87, 0.93)
        self.renderer.GradientBackgroundOn()
        self.top = vtk.vtkRenderer()
        self.top.SetViewport(0.0, 0.93, 1.0, 1.0)
        self.bottom = vtk.vtkRenderer()
        self.bottom.SetViewport(0.0, 0.0, 1.0, 0.12)
        for strip in (self.top, self.bottom):
            strip.SetBackground(1.0, 1.0, 1.0)
            self.window.AddRenderer(strip)
        self.window.AddRenderer(self.renderer)
        self.tilt = vtk.vtkTransform()
        self.tilt.RotateY(inclination)  # +x, the flow direction, points down the incline
        self.bounds = bounds
        self.inclination = inclination

    def add(self, prop):
        """A grain or contact actor, tilted with the scene."""
        prop.SetUserTransform(self.tilt)
        self.renderer.AddActor(prop)

    def caption(self, text):
        self.top.AddViewProp(caption(text, (0.012, 0.25), 16))

    def colour_bar(self, table, title):
        self.bottom.AddViewProp(scalar_bar(table))
        self.bottom.AddViewProp(caption(title, (0.03, 0.45), 18))

    def save(self, path):
        camera = self.renderer.GetActiveCamera()
        x0, x1, y0, y1, z0, z1 = self.bounds
        centre = [(x0 + x1) / 2, (y0 + y1) / 2, (z0 + z1) / 2]
        centre = list(self.tilt.TransformPoint(centre))
        size = max(x1 - x0, y1 - y0, z1 - z0)
        camera.SetFocalPoint(*centre)
        # From the front (-y), a little above and to the left: the down-slope side and the top.
        direction = [-0.45, -1.0, 0.42]
        norm = math.sqrt(sum(c * c for c in direction))
        camera.SetPosition(*[centre[i] + 2.6 * size * direction[i] / norm for i in range(3)])
        camera.SetViewUp(0.0, 0.0, 1.0)
        camera.SetViewAngle(30)
        self.renderer.ResetCamera()  # the same view direction, the whole scene in the frame
        camera.Zoom(1.55)
        self.renderer.ResetCameraClippingRange()
        self.window.Render()
        image = vtk.vtkWindowToImageFilter()
        image.SetInput(self.window)
        image.ReadFrontBufferOff()
        image.Update()
        writer = vtk.vtkPNGWriter()
        writer.SetCompressionLevel(9)
        writer.SetFileName(path)
        writer.SetInputConnection(image.GetOutputPort())
        writer.Write()
        self.window.Finalize()


def base_actor(particles):
    fixed = particles.GetPointData().GetArray("fixed")
    if fixed is None:
        return None
    base = subset(particles, lambda i: fixed.GetValue(i) != 0)
    if base.GetNumberOfPoints() == 0:
        return None
    return spheres(base, None, None, colour=(0.45, 0.45, 0.47))


def ghost_grains(particles):
    """The mobile grains, faint, behind a force network."""
    fixed = particles.GetPointData().GetArray("fixed")
    mobile = subset(particles, lambda i: fixed is None or fixed.GetValue(i) == 0)
    return spheres(mobile, None, None, opacity=0.07, colour=(0.55, 0.58, 0.62))


def main(argv):
    if len(argv) != 6:
        fail("usage: renderFrame.py CASE TIME OUTDIR WIDTH HEIGHT")
    case, time_name, out_dir = argv[1], argv[2], argv[3]
    width, height = int(argv[4]), int(argv[5])
    folder = os.path.join(case, time_name)
    particles_path = os.path.join(folder, "particles.vtp")
    if not os.path.isfile(particles_path):
        fail(particles_path + ": no such file")
    particles = read_polydata(particles_path)
    array(particles.GetPointData(), "radius", particles_path)
    velocity = array(particles.GetPointData(), "velocity", particles_path)
    units = Units(particles, case)
    bounds = particles.GetBounds()
    title_time = "t = " + time_name + " s"
    os.makedirs(out_dir, exist_ok=True)

    speed = vtk.vtkDoubleArray()
    speed.SetName("speed")
    fixed = particles.GetPointData().GetArray("fixed")
    for i in range(particles.GetNumberOfPoints()):
        vx, vy, vz = velocity.GetTuple3(i)
        speed.InsertNextValue(math.sqrt(vx * vx + vy * vy + vz * vz) / units.velocity)
    mobile_speeds = [speed.GetValue(i) for i in range(particles.GetNumberOfPoints())
                     if fixed is None or fixed.GetValue(i) == 0] or [0.0]
    top = max(mobile_speeds) or 1.0
    table = lookup_table(VELOCITY_COLOURS, 0.0, top)
    picture = Picture(width, height, bounds, units.inclination)
    mobile = subset(particles, lambda i: fixed is None or fixed.GetValue(i) == 0)
    mobile_speed = vtk.vtkDoubleArray()
    mobile_speed.SetName("speed")
    for i in range(particles.GetNumberOfPoints()):
        if fixed is None or fixed.GetValue(i) == 0:
            mobile_speed.InsertNextValue(speed.GetValue(i))
    picture.add(spheres(mobile, mobile_speed, table))
    base = base_actor(particles)
    if base is not None:
        picture.add(base)
    picture.colour_bar(table, units.velocity_label)
    picture.caption("Grains coloured by speed, " + title_time
                    + ("  (incline %g deg, flow to the right)" % units.inclination if units.inclination else ""))
    picture.save(os.path.join(out_dir, "velocity.png"))
    written = ["velocity.png"]

    contacts_path = os.path.join(folder, "contacts.vtp")
    if os.path.isfile(contacts_path):
        contacts = read_polydata(contacts_path, may_be_empty=True)  # a time folder may have no contacts
        if contacts.GetNumberOfCells() > 0:
            array(contacts.GetCellData(), "normalForce", contacts_path)
        for name, sign, colours, label in (("compressive", 1, COMPRESSIVE_COLOURS, "compressive"),
                                          ("tensile", -1, TENSILE_COLOURS, "tensile")):
            network = force_network(contacts, sign, units, 0.3 * units.min_diameter)
            picture = Picture(width, height, bounds, units.inclination)
            picture.add(ghost_grains(particles))
            if base is not None:
                picture.add(base_actor(particles))
            if network[0] is None:
                picture.caption("No %s contacts, %s" % (label, title_time))
            else:
                tubes, strongest, count, reference = network
                force_table = lookup_table(colours, 0.0, reference)
                mapper = vtk.vtkPolyDataMapper()
                mapper.SetInputConnection(tubes.GetOutputPort())
                mapper.SetLookupTable(force_table)
                mapper.SetScalarModeToUsePointFieldData()
                mapper.SelectColorArray("force")
                mapper.ScalarVisibilityOn()
                actor = vtk.vtkActor()
                actor.SetMapper(mapper)
                picture.add(actor)
                picture.colour_bar(force_table, units.force_label)
                picture.caption("%d %s pairs, %s (width by force; strongest %.3g %s)"
                                % (count, label, title_time, strongest, units.force_unit))
            picture.save(os.path.join(out_dir, name + ".png"))
            written.append(name + ".png")
    print("renderFrame: " + folder + " -> " + out_dir + "/ (" + ", ".join(written) + ")")


if __name__ == "__main__":
    main(sys.argv)
