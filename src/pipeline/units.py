"""Unit conversions shared by the stages (the FE works in mm–N–MPa–tonne–s)."""

#: kg/m³ → tonne/mm³ (1 kg/m³ = 1e-3 t / 1e9 mm³).
DENSITY_T_MM3_PER_KG_M3 = 1e-12
