"""Slider builders for the notebooks.

Each builder returns a small object holding the ipywidgets controls and the figure they drive,
so a test can set ``slider.value`` and assert on the result without a browser.
"""
