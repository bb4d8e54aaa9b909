"""DICOM header values read without trusting them: every number parsed, counted and checked finite.

pydicom converts decimal (DS) and integer (IS) strings lazily and raises a bare
``could not convert string to float`` (or returns ``nan``) for a hostile value.
The readers here parse the stored text themselves and raise
:class:`DicomSeriesError` with one line naming the file and the tag, e.g.
``file CT0004.dcm: RescaleSlope (0028,1053) is 'abc': not a decimal number``.
"""

from __future__ import annotations

import math
import re

import pydicom
from pydicom.datadict import dictionary_VR, tag_for_keyword
from pydicom.multival import MultiValue

# DICOM PS3.5 6.2: DS is a fixed or floating point number, IS an optionally signed integer
_DECIMAL = re.compile(r"^[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?$")
_INTEGER = re.compile(r"^[+-]?\d+$")
_TEXT_NUMBER_VRS = {"DS", "IS"}
_SHOWN_CHARS = 40


class DicomSeriesError(ValueError):
    """The DICOM input cannot be turned into one regular CT volume; the message names the file or tag."""


def tag_label(keyword: str) -> str:
    """``keyword (gggg,eeee)``, e.g. ``RescaleSlope (0028,1053)``.

    Examples
    --------
    >>> tag_label("ImagePositionPatient")
    'ImagePositionPatient (0020,0032)'
    """
    tag = tag_for_keyword(keyword)
    return f"{keyword} ({tag >> 16:04X},{tag & 0xFFFF:04X})"


def shown(parts: list[str]) -> str:
    """A stored value for a message: backslash-joined, cut to 40 characters, quoted (one line whatever it holds)."""
    text = "\\".join(parts)
    if len(text) > _SHOWN_CHARS:
        text = text[: _SHOWN_CHARS - 1] + "…"
    return repr(text)


def stored_text(header: pydicom.Dataset, keyword: str) -> list[str] | None:
    """The values of a text tag as stored (split at ``\\``, padding stripped); None when absent or empty.

    A value pydicom has not converted yet is read from its raw bytes, so a
    malformed number never reaches pydicom's converter.
    """
    tag = tag_for_keyword(keyword)
    if tag is None or tag not in header:
        return None
    value = header.get_item(tag).value
    if value is None:
        return None
    if isinstance(value, bytes):
        parts = value.decode("latin-1").split("\\")
    elif isinstance(value, (list, tuple, MultiValue)):
        parts = [str(v) for v in value]
    else:
        parts = [str(value)]
    parts = [p.strip(" \x00") for p in parts]
    return None if all(p == "" for p in parts) else parts


def numbers(
    header: pydicom.Dataset, keyword: str, where: str, count: int | None = None, required: bool = True
) -> list[float] | None:
    """Finite numbers of a DS or IS tag.

    Parameters
    ----------
    header : pydicom.Dataset
        One file's header.
    keyword : str
        DICOM keyword of a DS or IS tag.
    where : str
        Start of the error message, e.g. ``"file CT0004.dcm"``.
    count : int, optional
        Required number of values (value multiplicity).
    required : bool
        A missing or empty tag is an error (True) or gives None (False).

    Raises
    ------
    DicomSeriesError
        Missing (when required), wrong number of values, not a number, not finite.

    Examples
    --------
    >>> ds = pydicom.Dataset()
    >>> ds.PixelSpacing = ["0.5", "0.5"]
    >>> numbers(ds, "PixelSpacing", "file a.dcm", count=2)
    [0.5, 0.5]
    """
    label = tag_label(keyword)
    parts = stored_text(header, keyword)
    if parts is None:
        if required:
            raise DicomSeriesError(f"{where}: missing tag {label}")
        return None
    if count is not None and len(parts) != count:
        raise DicomSeriesError(f"{where}: {label} is {shown(parts)}: {len(parts)} values, expected {count}")
    pattern = _INTEGER if dictionary_VR(tag_for_keyword(keyword)) == "IS" else _DECIMAL
    values = []
    for part in parts:
        try:
            value = float(part)
        except ValueError:
            value = None
        if value is not None and not math.isfinite(value):
            raise DicomSeriesError(f"{where}: {label} is {shown(parts)}: not a finite number")
        if value is None or not pattern.match(part):
            kind = "an integer" if pattern is _INTEGER else "a decimal number"
            raise DicomSeriesError(f"{where}: {label} is {shown(parts)}: not {kind}")
        values.append(value)
    return values


def number(header: pydicom.Dataset, keyword: str, where: str, required: bool = True) -> float | None:
    """One finite number of a DS or IS tag (see :func:`numbers`)."""
    values = numbers(header, keyword, where, count=1, required=required)
    return None if values is None else values[0]


def unsigned(header: pydicom.Dataset, keyword: str, where: str, required: bool = True) -> int | None:
    """One value of a binary integer tag (US, e.g. Rows), or None when absent and not required.

    Raises
    ------
    DicomSeriesError
        Missing (when required), several values, or a value pydicom cannot decode.
    """
    label = tag_label(keyword)
    tag = tag_for_keyword(keyword)
    if tag not in header:
        if required:
            raise DicomSeriesError(f"{where}: missing tag {label}")
        return None
    if dictionary_VR(tag) in _TEXT_NUMBER_VRS:
        raise ValueError(f"{keyword} is a text number; use number()")
    try:
        value = header[tag].value
    except Exception as err:  # a malformed binary value: pydicom raises struct/Value errors
        raise DicomSeriesError(f"{where}: {label} cannot be decoded ({type(err).__name__})") from err
    if isinstance(value, (list, tuple, MultiValue)):
        if len(value) != 1:
            raise DicomSeriesError(f"{where}: {label} has {len(value)} values, expected 1")
        value = value[0]
    if value is None or value == "":
        if required:
            raise DicomSeriesError(f"{where}: missing tag {label}")
        return None
    return int(value)


def text(header: pydicom.Dataset, keyword: str) -> str | None:
    """A text tag as one string (multi-valued joined with ``\\``), None when absent or empty."""
    parts = stored_text(header, keyword)
    return None if parts is None else "\\".join(parts)
