"""CT input (paper §6.1, first paragraph): DICOM series → HU volume.

- :mod:`~pipeline.ct.dicom_io` – reading, checking and de-identifying a DICOM series; writing one;
- :mod:`~pipeline.ct.dicom_header` – header numbers parsed without trusting them (finite, counted, named);
- :mod:`~pipeline.ct.phantom` – the built-in forearm phantom (radius, ulna, carpals) with its ground truth;
- :mod:`~pipeline.ct.volume_io` – the HU volume on disk (NRRD, voxel → patient LPS mm) and voxel geometry.
"""
