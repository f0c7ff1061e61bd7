"""The shared base of ritzedu's explorers (ipywidgets 8 + matplotlib, Agg, no pyplot).

An :class:`Explorer` owns its state (controls, model, figure, artists) as
attributes, not notebook globals. Subclasses provide four hooks:

* :meth:`Explorer.make_controls` -> ``{name: widget}`` (built once);
* :meth:`Explorer.make_figure` -- create the axes and the artists once, on
  ``self.figure`` (a :class:`matplotlib.figure.Figure` with an Agg canvas);
* :meth:`Explorer.compute` and :meth:`Explorer.draw` -- recompute the results
  from ``self.values()`` and push them into the existing artists
  (``Line2D.set_data``, ``Text.set_text``, ``HTML.value``), never rebuilding
  the figure;

and may override :meth:`Explorer.dynamic_artists` (what is redrawn on each
refresh; the rest is rasterised once and blitted) and :meth:`Explorer.extra_views`
(tables under the picture). A new explorer (mode and whirl viewer, unbalance,
convergence) is one such subclass in its own module of ``ritzedu.widgets``.

Every control change runs :meth:`Explorer.refresh`: compute, draw, then render
the figure to PNG into an :class:`ipywidgets.Image`. An exception in a callback
is shown in the explorer's output area (``self.output``) and kept in
``self.error``; the last good picture stays. ``self.timings`` holds the seconds
spent in the last refresh (``compute``, ``draw``, ``render``, ``total``).

Small dense eigenproblems run fastest on one BLAS thread (and much faster
when other processes share the cores), so a refresh limits BLAS to one thread
when ``threadpoolctl`` is installed.
"""

from __future__ import annotations

import io
import time
import traceback
from contextlib import nullcontext

import ipywidgets as W

__all__ = ["Explorer"]


def _one_blas_thread():
    try:
        from threadpoolctl import threadpool_limits
    except ImportError:
        return nullcontext()
    return threadpool_limits(limits=1, user_api="blas")


class Explorer:
    """Base class: controls on top, the picture and any tables below, then an error area.

    The first refresh runs in the constructor; if it fails, the error is raised
    (bad arguments), while later failures only show in the output area.

    Parameters
    ----------
    figsize : (float, float), optional
        The picture's width and height in inches.
    dpi : int, optional
        Its resolution in dots per inch, > 0 (the live picture is ``figsize * dpi`` pixels).
    """

    title = "explorer"

    def __init__(self, figsize=(8.0, 4.5), dpi=80):
        from matplotlib.backends.backend_agg import FigureCanvasAgg
        from matplotlib.figure import Figure

        self.error = None
        self.timings = {}
        self.figure = Figure(figsize=figsize, dpi=dpi)
        FigureCanvasAgg(self.figure)
        self.output = W.Output(layout=W.Layout(max_height="12em", overflow="auto"))
        self.image = W.Image(format="png", layout=W.Layout(width=f"{figsize[0] * dpi:.0f}px"))
        self.controls = self.make_controls()
        self.make_figure()
        for control in self.controls.values():
            control.observe(self._changed, names="value")
        self.widget = self.layout()
        if not self.refresh():
            raise self.error

    # -- hooks for subclasses ---------------------------------------------------------
    def make_controls(self) -> dict:
        """The explorer's controls, built once by the constructor (a hook each explorer provides).

        Returns
        -------
        dict
            ``{name: widget}``: ipywidgets value widgets; each change of one runs :meth:`refresh`, and
            ``name`` is the key of :meth:`values` and :meth:`set`.

        Raises
        ------
        NotImplementedError
            On the base class.
        """
        raise NotImplementedError

    def make_figure(self) -> None:
        """Create the axes and the artists once, on ``self.figure`` (a hook each explorer provides).

        :meth:`draw` then only updates these artists; the figure is never rebuilt.

        Raises
        ------
        NotImplementedError
            On the base class.
        """
        raise NotImplementedError

    def compute(self, values: dict) -> None:
        """Recompute the explorer's results from the control values (a hook each explorer provides).

        Parameters
        ----------
        values : dict
            ``{name: value}`` of the controls (:meth:`values`), in the units the controls show.

        Raises
        ------
        NotImplementedError
            On the base class.
        Exception
            Any error of the analysis; :meth:`refresh` shows it in the output area.
        """
        raise NotImplementedError

    def draw(self) -> None:
        """Push the results of :meth:`compute` into the existing artists (a hook each explorer provides).

        Raises
        ------
        NotImplementedError
            On the base class.
        """
        raise NotImplementedError

    def extra_views(self) -> list:
        """Widgets shown under the picture (tables); none by default.

        Returns
        -------
        list of ipywidgets.Widget
            The widgets under the picture, in order (an explorer with tables returns its
            ``ipywidgets.HTML`` table); empty on the base class.
        """
        return []

    def layout(self):
        """The whole widget: the title, the controls, the picture, :meth:`extra_views` and the output area.

        Returns
        -------
        ipywidgets.VBox
            The box ``self.widget`` holds (built once by the constructor).
        """
        controls = W.VBox(list(self.controls.values()))
        return W.VBox([W.HTML(f"<b>{self.title}</b>"), controls, self.image, *self.extra_views(),
                       self.output])

    # -- machinery ------------------------------------------------------------------------
    def values(self) -> dict:
        """Current control values, ``{name: value}``.

        Returns
        -------
        dict
            ``{name: value}`` for every control of :meth:`make_controls`.

        See Also
        --------
        set
        """
        return {name: control.value for name, control in self.controls.items()}

    def _changed(self, change):
        self.refresh()

    def refresh(self) -> bool:
        """Recompute and redraw from the controls; False (and the error shown) on failure.

        Returns
        -------
        bool
            True when compute, draw and render succeeded (``self.timings`` then holds their seconds);
            False when one raised: the exception is kept in ``self.error`` and shown in the output area,
            never raised (the last good picture stays).
        """
        t0 = time.perf_counter()
        try:
            with _one_blas_thread():
                self.compute(self.values())
                t1 = time.perf_counter()
                self.draw()
            t2 = time.perf_counter()
            self.image.value = self.render()
            t3 = time.perf_counter()
        except Exception as exc:  # shown to the student, not raised into the event loop
            self.error = exc
            self.output.outputs = ()
            self.output.append_stderr(f"{type(exc).__name__}: {exc}\n")
            self.output.append_stderr("".join(traceback.format_exception(exc)[-3:]))
            return False
        self.error = None
        self.output.outputs = ()
        self.timings = {"compute": t1 - t0, "draw": t2 - t1, "render": t3 - t2, "total": t3 - t0}
        return True

    def dynamic_artists(self) -> list:
        """Artists that change on a refresh; the rest of the figure is drawn once and blitted.

        Returns
        -------
        list of matplotlib.artist.Artist
            The artists :meth:`render` redraws on each refresh; empty on the base class (nothing animated).
        """
        return []

    def render(self) -> bytes:
        """The figure as PNG bytes; the figure object is kept and reused.

        The static part (axes, ticks, labels, legend) is rasterised once; each
        refresh restores it and draws only :meth:`dynamic_artists` on top.

        Returns
        -------
        bytes
            The picture as PNG, of ``figsize`` times ``dpi`` pixels.
        """
        from PIL import Image

        canvas = self.figure.canvas
        dynamic = self.dynamic_artists()
        if getattr(self, "_background", None) is None:
            for artist in dynamic:
                artist.set_animated(True)
            canvas.draw()
            self._background = canvas.copy_from_bbox(self.figure.bbox)
        canvas.restore_region(self._background)
        for artist in dynamic:
            self.figure.draw_artist(artist)
        buffer = io.BytesIO()
        Image.frombuffer("RGBA", canvas.get_width_height(), canvas.buffer_rgba()).save(
            buffer, format="png", compress_level=1)
        return buffer.getvalue()

    def set(self, **values) -> bool:
        """Set several controls with one refresh (e.g. ``set(kyy=500, terms=8)``).

        Parameters
        ----------
        **values : object
            New values by control name (a name of :meth:`values`), each valid for its widget.

        Returns
        -------
        bool
            What :meth:`refresh` returns: True when the explorer redrew, False when it failed.

        Raises
        ------
        KeyError
            For a name that is no control (the message lists the controls).
        traitlets.TraitError
            For a value the widget refuses.

        See Also
        --------
        values, refresh
        """
        unknown = set(values) - set(self.controls)
        if unknown:
            raise KeyError(f"unknown control {sorted(unknown)[0]!r}; controls: {', '.join(self.controls)}")
        for name, value in values.items():
            self.controls[name].unobserve(self._changed, names="value")
            try:
                self.controls[name].value = value
            finally:
                self.controls[name].observe(self._changed, names="value")
        return self.refresh()

    def static_html(self, dpi: int = 160) -> str:
        """The explorer as it stands, as static HTML: its figure and its tables, no controls.

        This is what the course book shows (it has no kernel to move the sliders): a ``<figure>``
        with the picture as an inline PNG at ``dpi`` (twice the live resolution by default, so it
        stays sharp on the page), the HTML tables of :meth:`extra_views`, and a caption saying that
        the explorer is live in JupyterLab. Nothing is fetched from the network.

        Parameters
        ----------
        dpi : int, optional
            The resolution of the inline PNG, in dots per inch, > 0.

        Returns
        -------
        str
            One ``<figure>`` element: the picture, the tables and a caption naming the control values.
        """
        import base64
        import html

        buffer = io.BytesIO()
        self.figure.savefig(buffer, format="png", dpi=dpi)  # a full draw, the animated artists included
        png = base64.b64encode(buffer.getvalue()).decode("ascii")
        controls = ", ".join(f"{name} = {value}" for name, value in self.values().items())
        alt = html.escape(f"{self.title} at {controls}", quote=True)
        tables = "".join(f"<div>{view.value}</div>" for view in self.extra_views() if isinstance(view, W.HTML))
        return (f'<figure class="rz-explorer-static"><img src="data:image/png;base64,{png}" alt="{alt}">'
                f"{tables}<figcaption>{html.escape(self.title)}, a static view at {html.escape(controls)}. "
                "Run the notebook in JupyterLab to move the controls.</figcaption></figure>")

    def _repr_mimebundle_(self, include=None, exclude=None, **kwargs):
        """The live widget, plus a static HTML view for front ends without a widget manager.

        JupyterLab shows the widget (its renderer outranks HTML); the course book, which
        is built without any widget JavaScript, shows :meth:`static_html`.
        """
        data = self.widget._repr_mimebundle_(include=include, exclude=exclude, **kwargs)
        if isinstance(data, tuple):  # (data, metadata)
            data = data[0]
        wanted = (include is None or "text/html" in include) and not (exclude and "text/html" in exclude)
        if wanted:
            data = dict(data, **{"text/html": self.static_html()})
        return data
