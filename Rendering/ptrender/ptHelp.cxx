// The text of `ptrender --help` (see ptHelp.h).

#include "ptHelp.h"

#include "vtkPTVolumeMapper.h"

namespace ptrender
{

const char* const Usage =
  "usage: ptrender [--input FILE] [--scalar NAME] [--component K|magnitude] [--tf tf.json] "
  "[--camera camera.json] [--size W H] [--method NAME] [--sort ORDERING] "
  "[--blend composite|maximum|minimum|average] "
  "[--shade [--ambient A] [--diffuse D] [--specular S] [--specular-power P] "
  "[--shade-gradient cell|smoothed] [--light X Y Z]...] "
  "[--isosurface V[:A]]... [--integration exponential|linear] "
  "[--opacity-model vtk|linear-tau] [--output out.png] [--raw out.npy] [--frames N] "
  "[--interactive [RATE]] [--background-grid] [--grid-bars N] [--grid-bars-width F] "
  "[--grid-bars-color R G B] [--save-tf FILE] [--save-camera FILE] [--help]";

// Internal linkage (const): only HelpText() shows it.
const char* const Help = R"(
Renders a tetrahedral (or any volumetric) data set with the Projected
Tetrahedra mapper, vtkPTVolumeMapper, offscreen, and writes a PNG; or, with
--method reference, computes the exact image (README.md) on the CPU
(vtkPTReferenceRenderer, no OpenGL) for the same scene.

Input
  --input FILE        .vtu .vti .vts .vtr .vtm .pvtu .pvti .pvts .pvtr (VTK XML),
                      .vtk (legacy, any data set type), .ex2 .exo .e .g (Exodus II,
                      all nodal and element variables, first time step; blocks
                      merged), .mha .mhd (MetaImage), .nrrd .nhdr. Polygonal data
                      is refused. Cells that are not tetrahedra are split by
                      vtkPTTetrahedralize (0-, 1-, 2-D cells are dropped).
                      Without --input: the built-in scene (vtkPTBuiltInScene): the
                      paper's binary star, vtkPTBinaryStarSource (33x33x15 grid,
                      point scalars "density" in [0, 1]) through vtkPTTetrahedralize
                      (71,680 tetrahedra), with its transfer function and camera.
  --scalar NAME       point array to render. Default: the active point scalars,
                      else the first point array that is not an id array. A cell
                      array (when no point array has that name, or the data has
                      only cell arrays) is averaged to the points by the mapper
                      (CellScalarsToPoints); a note on stderr says so.
  --component K|magnitude
                      component of a multi-component array (default 0).

Scene (formats: README.md, "Scene files"). tf.json needs color, opacity
(sorted by s, values in [0, 1]), unit_distance (> 0) and background; opacity_model is
optional. camera.json needs position, focal_point, view_up, and view_angle
(perspective) or parallel_scale (parallel_projection: true); parallel_projection
(default false) and clipping_range are optional. Other keys are ignored.
  --tf tf.json        transfer function. Default: colour dark blue -> orange ->
                      white over the scalar range, opacity 0 up to 5% of the range
                      rising linearly to 0.6 at its top, unit_distance = diagonal of
                      the bounds / 20, background black. The built-in scene has its
                      own (see --save-tf).
  --camera camera.json
                      camera. Default: ResetCamera on the data after turning the
                      view 30 degrees in azimuth and 20 in elevation (the
                      built-in scene: a 30-degree perspective from above and to the
                      side of the two lobes, its own clipping range). Without
                      clipping_range the clipping range is reset to the data's
                      bounds (ResetCameraClippingRange) for every frame.
  --save-tf FILE, --save-camera FILE
                      write the transfer function / camera actually used (clipping
                      range included), in the same format, for other tools.
  --opacity-model vtk|linear-tau
                      overrides the tf.json "opacity_model" (default vtk).
  --integration exponential|linear
                      section 2.5 opacity at the thick vertex (default exponential).
  --sort automatic|centroid|mpvo|order-independent
                      visibility ordering (default automatic: MPVO; when the
                      mesh is not convex or the order has cycles, MPVO checked
                      per pixel in the same pass, and the A-buffer only for
                      the box around the pixels where the check finds
                      fragments out of order (the whole frame when that box
                      is over half of it); --frames reports the one used,
                      order_verified, order_violations and abuffer_region:
                      x, y, width, height of what the A-buffer drew).
  --blend composite|maximum|minimum|average
                      blend mode (default composite), as vtkVolumeMapper's and
                      ParaView's "Blend Mode": maximum / minimum intensity
                      projection (colour and opacity of the ray's largest /
                      smallest scalar) or average (grey: the opacity-weighted
                      normalized scalar averaged along the ray). Exact for both
                      methods and the reference, and unsorted (--sort does not
                      apply; --frames reports ordering_used "none").
  --shade             shading (vtkVolumeProperty's Shade, ParaView's "Shade"):
                      the emission lit from each cell's constant scalar gradient
                      with the lights, as VTK's GPU ray cast mapper lights image
                      data; exact for the exact method and the reference (the
                      classic method lights each cell once). Composite only.
  --ambient A, --diffuse D, --specular S, --specular-power P
                      the property's lighting coefficients (defaults VTK's:
                      0, 0.7, 0.2, 10; A, D, S in [0, 1], P in [0, 128]).
  --shade-gradient cell|smoothed
                      the gradient that lights a cell (vtkPTVolumeMapper's
                      SetShadeGradient): cell (default) its constant one;
                      smoothed, per point the volume-weighted mean of its
                      cells' gradients, interpolated at each segment's midpoint
                      (exact for the exact method and the reference; classic
                      lights its vertices with it).
  --light X Y Z       a directional scene light shining from (X, Y, Z) towards
                      the origin (white, intensity 1); repeat for more. Without
                      it, one headlight (VTK's default lighting).
  --isosurface V[:A]  an isosurface of value V embedded in the volume (the
                      volume property's isovalues; repeat for more, after
                      tf.json's "isosurfaces"): where a pixel's ray crosses V,
                      the transfer function's colour at V is composited there
                      with opacity A in [0, 1] (default: the scalar opacity at
                      V, as VTK's isosurface blend), between the volume in
                      front and behind. Exact for the exact method and the
                      reference; marching tetrahedra for classic. Composite
                      only; a NaN V is an error, a V out of range draws nothing.
  --method NAME       rendering method of vtkPTVolumeMapper (default classic,
                      the 1990 paper); known: @METHODS@. Or `reference`: the
                      exact CPU ray caster vtkPTReferenceRenderer instead of the
                      mapper, for the same mesh, scalars, transfer function,
                      opacity model, background (--background-grid included)
                      and camera (its clipping range reset to the data's bounds
                      exactly as for the mapper when camera.json has none). It
                      needs no display. --integration does not apply to it.
  --background-grid   the paper's section 3 background: thin white lines every
                      32 pixels on black, behind the volume (replaces the
                      tf.json background).
  --grid-bars N       the paper's section 4 grid bars: thin opaque boxes along
                      the data's bounding box and N evenly spaced planes per
                      axis between its faces (vtkPTVolumeMapper::SetGridBars;
                      default 0, none; at most 100), drawn as opaque geometry
                      before the volume, so that the volume ends at them. Not
                      with --method reference. --raw stays the volume alone
                      (over the background; the volume ends at the bars).
  --grid-bars-width F a bar's side as a fraction of the bounds' diagonal
                      (default 0.005).
  --grid-bars-color R G B
                      the bars' colour, lit by the renderer's light (default
                      1 1 1).

Output
  --size W H          image size in pixels (default 512 512).
  --output out.png    RGB PNG of the first frame (default ./ptrender.png).
  --raw out.npy       the first frame as float32 H x W x 4 RGBA (NumPy .npy v1.0),
                      row 0 at the top, in float throughout: the mapper's own
                      float buffer (vtkPTVolumeMapper::GetLastVolumeImage,
                      premultiplied C and opacity A of the volume alone), with
                      RGB = C + (1 - A) * background composited here in float
                      (tf.json's background, or the grid of --background-grid)
                      and A the volume's opacity. The PNG is the 8-bit window,
                      so it differs from RGB by its rounding (the window has 8
                      bits per channel). With --method reference: RGB is the
                      exact pixel C + T * background and A = 1 - T (T the
                      pixel ray's transmittance), the same convention, so the
                      two compare directly; its PNG holds RGB rounded to 8 bits.
  --frames N          after the first frame, render N more while orbiting the
                      camera by 360/N degrees in azimuth each, and print one JSON
                      line on stdout:
                      {"frames":N,"tetrahedra":T,"triangles":median,
                       "median_s":{"sort":..,"classify_decompose":..,"draw":..,
                       "total":..},"method":"classic","size":[W,H]}
                      (total is the wall time of vtkRenderWindow::Render plus
                      glFinish). With --method reference every frame is computed
                      again: "method":"reference", "triangles":0, an extra
                      "segments" (median ray-tetrahedron segments), and median_s
                      has total = the wall time of vtkPTReferenceRenderer::Render
                      and 0 for the mapper's stages. With --frames the progress
                      report goes to stderr so that stdout holds only that line.
                      The line also gives "image_sample_distance" (the median of
                      the frames: 1, the full image, for still frames).
  --interactive [RATE]
                      with --frames, for the mapper: the orbit is rendered twice,
                      first as a drag, the render window asking for RATE frames
                      per second (default 10; vtkRenderWindowInteractor asks for
                      15, ParaView for 5; at least 1), then as still frames (the
                      window asking for 0.0001, as when the camera stops). The
                      mapper's AutoAdjustSampleDistances then draws the
                      interactive frames on a coarser pixel grid, its image
                      sample distance following each frame's time against
                      the 1/RATE s allowed (vtkPTVolumeMapper.h, at most 10
                      times coarser). The JSON line's median_s
                      and image_sample_distance are the still frames', and
                      "interactive" adds the drag's:
                      {"desired_update_rate":RATE,"allocated_s":median,
                       "frames":N,"median_s":{...as above},
                       "image_sample_distance":{"median":..,"min":..,"max":..,
                       "last":..},"image_size":[w,h] (last frame)}

Without --frames, stdout reports what was read and how long each stage took
(read input, tetrahedralize, first frame with the mapper's sort,
classify+decompose and draw times, write). The mapper's SynchronizeTiming is
on, so draw times include the rasterization. With --method reference the
first frame reports the reference's wall time, threads, ray segments and
integrated pieces.

Exit status: 0 success; 2 bad usage or input (unknown option, missing or
unreadable file, malformed tf.json or camera.json, unknown scalar, no 3-D
cells); 1 rendering failure (including any VTK error while rendering). Every
failure prints exactly one line on stderr, "ptrender: error: ...". Warnings
from VTK and notes (one line each, "ptrender: warning: ...", "ptrender:
note: ...") are printed on stderr once a run has succeeded.

On a terminal (stderr a tty), a stage that runs for more than a second
(tetrahedralize, the first frame's MPVO face adjacency, a reference render)
shows a one-line progress bar on stderr, cleared when it ends;
PTRENDER_PROGRESS_DELAY=seconds changes that second. Never when stderr is
redirected.
)";

std::string KnownMethods()
{
  std::string names;
  for (int m = 0; vtkPTVolumeMapper::GetMethodName(m); ++m)
  {
    names += (m ? ", " : "") + std::string(vtkPTVolumeMapper::GetMethodName(m));
  }
  return names;
}

std::string HelpText()
{
  std::string help = Help;
  help.replace(help.find("@METHODS@"), 9, KnownMethods());
  return std::string(Usage) + "\n" + help;
}

} // namespace ptrender
