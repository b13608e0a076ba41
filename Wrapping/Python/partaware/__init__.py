"""PartAware: VTK filters for the part-aware surface metric (Liu, Zhang, Shamir, Cohen-Or 2009).

    from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter
    from partaware import vtkPartAwareOFFReader, vtkPartAwareReferencePoints, \
        vtkPartAwareVolumetricShapeImage, vtkPartAwareDistance

Every class of the C++ module PartAware::Filters is here; see the README for each filter.
"""
# The wrapped module links against these VTK modules; importing them first registers their
# Python types (vtkPolyDataAlgorithm, ...) so the PartAware classes can derive from them.
from vtkmodules import vtkCommonCore, vtkCommonDataModel, vtkCommonExecutionModel, vtkIOCore  # noqa: F401

from .PartAwareFilters import *  # noqa: F401,F403

__version__ = "0.1.0"
