"""Type stub and the one list of drilltutor's public names (read by ``__init__.py``).

Every public name of the package, with the module it comes from.  Type checkers read this
file; at run time ``drilltutor/__init__.py`` parses it: the foundation modules load with the
package, every other name on first use (PEP 562).
"""

from .errors import DrilltutorError as DrilltutorError
from .errors import ParameterError as ParameterError
from .errors import ParameterTypeError as ParameterTypeError
from .errors import ResourceLimitError as ResourceLimitError
from .errors import SolverError as SolverError
from .frequency import H_DPM as H_DPM
from .frequency import bode_models as bode_models
from .friction import FrictionLaw as FrictionLaw
from .hopf import CriticalSpeed as CriticalSpeed
from .hopf import critical_omega0 as critical_omega0
from .limits import DEFAULT_LIMITS as DEFAULT_LIMITS
from .limits import Limits as Limits
from .lumped import H_LPM as H_LPM
from .lumped import simulate_lumped as simulate_lumped
from .models import AtEquilibrium as AtEquilibrium
from .models import EnergyTest as EnergyTest
from .models import Filippov as Filippov
from .models import FirstOrder as FirstOrder
from .models import Perturbed as Perturbed
from .models import Rest as Rest
from .models import SaveAt as SaveAt
from .models import SimulationResult as SimulationResult
from .models import SweepOptions as SweepOptions
from .models import TorsionalModel as TorsionalModel
from .models import equilibrium as equilibrium
from .models import simulate as simulate
from .models import sweep_omega0 as sweep_omega0
from .operating import PAPER_GAINS as PAPER_GAINS
from .operating import PAPER_POINT as PAPER_POINT
from .operating import Gains as Gains
from .operating import OperatingPoint as OperatingPoint
from .operating import as_gains as as_gains
from .operating import as_point as as_point
from .paper import LABELS as LABELS
from .paper import PRINTED as PRINTED
from .paper import ref as ref
from .parallel import map_jobs as map_jobs
from .parameters import FrictionParameters as FrictionParameters
from .parameters import LumpedParameters as LumpedParameters
from .parameters import NormalizedParameters as NormalizedParameters
from .parameters import PhysicalParameters as PhysicalParameters
from .parameters import delay_robust as delay_robust
from .parameters import kp_delay_bound as kp_delay_bound
from .parameters import mu_max as mu_max
from .parameters import normalize as normalize
from .practical import PAPER as PAPER
from .practical import STICK_VALID as STICK_VALID
from .practical import BoundCurve as BoundCurve
from .practical import BoundOptions as BoundOptions
from .practical import PracticalBound as PracticalBound
from .practical import PracticalMatrices as PracticalMatrices
from .practical import bound_curve as bound_curve
from .practical import build_practical as build_practical
from .practical import practical_bound as practical_bound
from .region import TwoSidedMap as TwoSidedMap
from .region import two_sided_map as two_sided_map
from .report import PaperComparison as PaperComparison
from .report import numbers_json as numbers_json
from .report import paper_numbers as paper_numbers
from .sharp import BestBound as BestBound
from .sharp import best_bound as best_bound
from .sharp import compare_methods as compare_methods
from .spectrum import SpectralVerdict as SpectralVerdict
from .spectrum import characteristic_function as characteristic_function
from .spectrum import rightmost_roots as rightmost_roots
from .spectrum import spectral_verdict as spectral_verdict
from .spectrum import true_decay_rate as true_decay_rate
from .theorem1 import StabilityMap as StabilityMap
from .theorem1 import Theorem1Matrices as Theorem1Matrices
from .theorem1 import build_matrices as build_matrices
from .theorem1 import decay_rate as decay_rate
from .theorem1 import stability as stability
from .theorem1 import stability_map as stability_map

__version__: str
__all__: list[str]
