# graph runtime (filled in below)
