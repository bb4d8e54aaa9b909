"""From the HU volume to the FE mesh with materials (paper §6.1, eq. 6.1).

- :mod:`~pipeline.mesh.segmentation` – the whole-bone radius mask (Mimics' thresholding, fill and separation);
- :mod:`~pipeline.mesh.segmentation_qc` – cut-plane check and the QC figure of a segmentation;
- :mod:`~pipeline.mesh.surface` – marching cubes, smoothing and remeshing of the bone surface;
- :mod:`~pipeline.mesh.tetmesh` – 4- and 10-node tetrahedra and their quality;
- :mod:`~pipeline.mesh.bone_axes` – long axis, ends and length of the bone;
- :mod:`~pipeline.mesh.materials` – per-element density and Young's modulus (eq. 6.1 and other laws).
"""
