"""The results viewer: one self-contained HTML page per dataset (``results/<dataset>/viewer.html``).

- :mod:`~pipeline.viewer.encode` – typed arrays as gzip + base64 strings, 16-bit quantisation;
- :mod:`~pipeline.viewer.data` – what the page shows, read from the stage files: the bone's boundary
  surface in the bone frame, the FE cases' frames and robust peak sites (§6.3), the CT and the
  segmentation (§6.1), the fall histories for the Fig 7 stick figure (§3–5);
- :mod:`~pipeline.viewer.page` – the page itself: data and the offline JavaScript bundle
  (``workflow/viewer/``, three.js) inlined into one HTML file.
"""
