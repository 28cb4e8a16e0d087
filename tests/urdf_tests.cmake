# Tests of URDF input: the importer, bad URDF files, real robots against MuJoCo.
