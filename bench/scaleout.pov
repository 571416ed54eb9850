// bench/scaleout's scene: a lit sphere in thin fog, cheap per sample but noisy in every pixel
camera { location <0, 1, -5> look_at 0 }
light_source { <2, 4, -3> rgb 2 }
sphere { 0, 1 pigment { rgb <0.8, 0.5, 0.3> } }
plane { y, -1 pigment { rgb 0.6 } }
box { -3, 3 hollow pigment { rgbt 1 } interior { media { scattering { 1, 0.05 } } } }
