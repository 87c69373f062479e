# tests mirror src/ and sim/
