# Weighting-factor coefficients of the clump drag model, Lohse & Palzer 2019, Table 1
# (coefficients of Eq. 4). Exactly the 16 keys A..P; see docs/drag_models.md.
A: 0.272444
B: 0.179754
C: -0.380534
D: 5.650548
E: 0.860548
F: 0.711180
G: 0.034872
H: -0.021070
I: 2.993242
J: 2.077819
K: 0.216286
L: 0.256386
M: 1.689610
N: 0.127088
O: -0.004679
P: -0.097940
