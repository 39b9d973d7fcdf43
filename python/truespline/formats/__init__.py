"""The file formats of the tools users already have: DXF (CAD, through
ezdxf; extra ``.[cad]``). Each format module imports its library
when used and names the extra to install when it is missing. fontTools
pens need no module here: ``Elastica.draw(pen)`` / ``Spline.draw(pen)``."""
