"""Data files shipped with triune: the default building and the thesis' Table 5.3."""
