# Conda / Binder environment. The versions below are the ones in constraints.txt (a test checks
# that the two agree); pip installs them and then the workbook itself.
name: jumplab
channels:
  - conda-forge
dependencies:
  - python=3.11
  - pip
  - pip:
      - numpy==2.4.6
      - scipy==1.17.1
      - sympy==1.14.0
      - matplotlib==3.11.2
      - ipywidgets==8.1.9
      - pillow==13.0.0
      - threadpoolctl==3.8.0
      - pyvista==0.49.3
      - vtk==9.7.2
      - mujoco==4.0.0
      - jupyterlab==4.6.7
      - ipykernel==7.4.0
      - jupytext==1.19.6
      - trame-pyvista==0.3.6
      - trame==4.0.0
      - trame-vtk==2.11.17
      - trame-vuetify==3.3.0
      - trame-jupyter-extension==2.1.4
      - pytest==9.2.0
      - pytest-xdist==3.9.0
      - nbval==0.11.0
      - hypothesis==6.173.2
      - nbformat==5.11.1
      - nbclient==0.11.0
      - bvh==0.3
      - ruff==0.17.7
      - playwright==1.66.0
      - -e .
