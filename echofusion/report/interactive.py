"""The interactive parts of ``report.html``, offline: plotly.js is embedded once from the plotly
Python package (nothing is fetched when the page is viewed).

* :func:`mesh_view` -- the fused mesh (rotate, zoom), model frame, mm.
* :func:`frame_slider` -- a slider through the frames: each frame's central xy slice with its
  label's contour over it.
* :func:`status_script` -- after loading, the page checks itself (plotly present, every figure
  drawn, the slider's steps work, no script error, no resource fetched from the network) and writes
  the result into ``<pre id="report-status">`` as JSON; the report shows it at the bottom.
"""

from __future__ import annotations

import json

import numpy as np

MAX_MESH_TRIANGLES = 30000
MAX_SLIDER_FRAMES = 40
MAX_SLIDER_PIXELS = 96


def plotly_script() -> str:
    """``<script>`` holding plotly.js, from the installed plotly package."""
    from plotly.offline import get_plotlyjs

    return f"<script>{get_plotlyjs()}</script>"


def _div(fig, div_id: str) -> str:
    return fig.to_html(full_html=False, include_plotlyjs=False, div_id=div_id,
                       config={"displaylogo": False, "responsive": True})


def mesh_view(vertices_mm: np.ndarray, triangles: np.ndarray, div_id: str = "mesh-view",
              title: str = "Fused mesh (model frame), drag to rotate, scroll to zoom") -> str:
    """A plotly ``Mesh3d`` of the mesh (decimated to at most MAX_MESH_TRIANGLES), axes in mm."""
    import plotly.graph_objects as go

    from echofusion.report.figures import decimate

    v, t = decimate(np.asarray(vertices_mm, float), np.asarray(triangles), MAX_MESH_TRIANGLES)
    fig = go.Figure(go.Mesh3d(x=v[:, 0].round(2), y=v[:, 1].round(2), z=v[:, 2].round(2), i=t[:, 0], j=t[:, 1],
                              k=t[:, 2], color="#d9b38c", flatshading=False, name="mesh",
                              lighting={"ambient": 0.45, "diffuse": 0.8, "specular": 0.2}))
    fig.update_layout(title=title, height=520, margin={"l": 0, "r": 0, "t": 40, "b": 0},
                      scene={"aspectmode": "data", "xaxis_title": "x (mm)", "yaxis_title": "y (mm)",
                             "zaxis_title": "z (mm)"})
    return _div(fig, div_id)


def _shrink(array: np.ndarray) -> np.ndarray:
    step = max(1, int(np.ceil(max(array.shape) / MAX_SLIDER_PIXELS)))
    return array[::step, ::step]


def frame_slider(frames: list[tuple[str, np.ndarray, np.ndarray | None]], div_id: str = "frame-slider") -> str:
    """A slider through ``frames`` = (name, xy slice (Y, X), label slice (Y, X) or None): the slice
    in grey with the label's contour in orange; one slider step per frame (at most
    MAX_SLIDER_FRAMES, evenly spread)."""
    import plotly.graph_objects as go

    if len(frames) > MAX_SLIDER_FRAMES:
        keep = np.linspace(0, len(frames) - 1, MAX_SLIDER_FRAMES).round().astype(int)
        frames = [frames[k] for k in keep]
    top = max(float(np.max(f[1])) for f in frames) or 1.0
    fig = go.Figure()
    for k, (name, slice_, label) in enumerate(frames):
        grey = np.round(_shrink(np.asarray(slice_, float)) / top * 255).astype(np.uint8)
        fig.add_trace(go.Heatmap(z=grey, colorscale="Gray", showscale=False, visible=k == 0, name=name,
                                 hovertemplate="x %{x}, y %{y}: %{z}<extra></extra>"))
        mask = np.zeros_like(grey) if label is None else (_shrink(np.asarray(label)) > 0).astype(np.uint8)
        fig.add_trace(go.Contour(z=mask, showscale=False, visible=k == 0, name=f"{name} label",
                                 contours={"start": 0.5, "end": 0.5, "size": 1, "coloring": "none"},
                                 line={"color": "#ff5a36", "width": 2}, hoverinfo="skip"))
    steps = []
    for k, (name, _, _) in enumerate(frames):
        visible = [False] * (2 * len(frames))
        visible[2 * k] = visible[2 * k + 1] = True
        steps.append({"method": "restyle", "label": name, "args": [{"visible": visible}]})
    fig.update_layout(height=520, margin={"l": 40, "r": 10, "t": 40, "b": 10},
                      title="Frames: central xy slice with the label contour (drag the slider)",
                      sliders=[{"active": 0, "steps": steps, "currentvalue": {"prefix": "frame "}}],
                      yaxis={"scaleanchor": "x", "autorange": "reversed", "title": "y (pixels)"},
                      xaxis={"title": "x (pixels)"})
    return _div(fig, div_id)


def status_script(figure_ids: list[str], slider_id: str | None) -> str:
    """The page's self-check (see the module docstring)."""
    ids = json.dumps(figure_ids)
    slider = json.dumps(slider_id)
    return f"""<pre id="report-status">checking...</pre>
<script>
(function () {{
  var errors = [];
  window.addEventListener("error", function (e) {{ errors.push(String(e.message || e)); }});
  function check() {{
    var out = {{plotly: typeof window.Plotly !== "undefined", figures: {{}}, slider_steps: null,
               slider_works: null, errors: errors, network: []}};
    {ids}.forEach(function (id) {{
      var div = document.getElementById(id);
      out.figures[id] = !!(div && div._fullLayout && div.querySelector(".main-svg") &&
                           (div.data || []).length > 0 && !div.querySelector(".no-webgl"));
    }});
    var sliderId = {slider};
    if (sliderId && out.plotly) {{
      var s = document.getElementById(sliderId);
      var steps = s && s.layout.sliders ? s.layout.sliders[0].steps : [];
      out.slider_steps = steps.length;
      try {{
        var last = steps[steps.length - 1];
        Plotly.restyle(s, last.args[0]);
        out.slider_works = s.data[s.data.length - 2].visible === true && s.data[0].visible === false;
        Plotly.restyle(s, steps[0].args[0]);
      }} catch (e) {{ errors.push("slider: " + e); out.slider_works = false; }}
    }}
    (performance.getEntriesByType("resource") || []).forEach(function (r) {{
      if (!/^(data|blob|about):/.test(r.name)) out.network.push(r.name);
    }});
    out.ok = out.plotly && errors.length === 0 && out.network.length === 0 &&
             Object.keys(out.figures).every(function (k) {{ return out.figures[k]; }}) &&
             (sliderId === null || out.slider_works === true);
    document.getElementById("report-status").textContent = JSON.stringify(out);
  }}
  window.addEventListener("load", function () {{ setTimeout(check, 500); }});
}})();
</script>"""
