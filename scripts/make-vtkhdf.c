/* Writes a small VTK HDF image (format version 1.0, what VTK 9.1's
 * vtkHDFReader reads): a 16 x 12 x 10 grid with a point array "Density".
 * Built and run by make-format-data.py:  h5cc make-vtkhdf.c && ./a.out OUT
 */
#include <hdf5.h>
#include <math.h>
#include <string.h>

static void attribute(hid_t group, const char* name, hid_t type, hsize_t n, const void* data)
{
  hid_t space = H5Screate_simple(1, &n, NULL);
  hid_t a = H5Acreate2(group, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
  H5Awrite(a, type, data);
  H5Aclose(a);
  H5Sclose(space);
}

int main(int argc, char** argv)
{
  enum { NX = 16, NY = 12, NZ = 10 };
  static float density[NZ][NY][NX];
  const long long version[2] = { 1, 0 };
  const long long extent[6] = { 0, NX - 1, 0, NY - 1, 0, NZ - 1 };
  const double origin[3] = { -0.75, -0.55, -0.45 };
  const double spacing[3] = { 0.1, 0.1, 0.1 };
  const double direction[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
  const char* kind = "ImageData";
  hid_t file, root, points, text, space, set;
  hsize_t dims[3] = { NZ, NY, NX };
  int i, j, k;
  if (argc < 2)
  {
    return 2;
  }
  for (k = 0; k < NZ; ++k)
    for (j = 0; j < NY; ++j)
      for (i = 0; i < NX; ++i)
      {
        const double x = origin[0] + 0.1 * i, y = origin[1] + 0.1 * j, z = origin[2] + 0.1 * k;
        density[k][j][i] = (float)(sin(4 * x) * cos(3 * y) + z);
      }
  file = H5Fcreate(argv[1], H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  root = H5Gcreate2(file, "VTKHDF", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  attribute(root, "Version", H5T_NATIVE_LLONG, 2, version);
  text = H5Tcopy(H5T_C_S1);
  H5Tset_size(text, strlen(kind));
  H5Tset_strpad(text, H5T_STR_NULLPAD);
  {
    hid_t scalar = H5Screate(H5S_SCALAR);
    hid_t a = H5Acreate2(root, "Type", text, scalar, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(a, text, kind);
    H5Aclose(a);
    H5Sclose(scalar);
  }
  attribute(root, "WholeExtent", H5T_NATIVE_LLONG, 6, extent);
  attribute(root, "Origin", H5T_NATIVE_DOUBLE, 3, origin);
  attribute(root, "Spacing", H5T_NATIVE_DOUBLE, 3, spacing);
  attribute(root, "Direction", H5T_NATIVE_DOUBLE, 9, direction);
  points = H5Gcreate2(root, "PointData", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  space = H5Screate_simple(3, dims, NULL);
  set = H5Dcreate2(points, "Density", H5T_IEEE_F32LE, space, H5P_DEFAULT, H5P_DEFAULT,
    H5P_DEFAULT);
  H5Dwrite(set, H5T_NATIVE_FLOAT, H5S_ALL, H5S_ALL, H5P_DEFAULT, density);
  H5Dclose(set);
  H5Sclose(space);
  H5Gclose(points);
  H5Tclose(text);
  H5Gclose(root);
  H5Fclose(file);
  return 0;
}
