print(io, os, dofile, load, require, package, debug)
