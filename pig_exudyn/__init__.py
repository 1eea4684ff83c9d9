"""pig_exudyn: Exudyn multibody studies of a pipeline inspection gauge passing a girth weld.

Data flows one way: study YAML -> validated SI config (:mod:`config`, :mod:`study`) -> Exudyn
system (:mod:`model`) -> solved time series (:mod:`simulation`, :mod:`solver`) -> analysis
(:mod:`analysis`) -> result folder (:mod:`runner`).
"""
__version__ = "0.1.0"
