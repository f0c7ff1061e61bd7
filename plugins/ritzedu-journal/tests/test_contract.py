"""The plugin's own tests: ritzedu's shipped bearing-model contract suite, run on ShortJournal."""

from ritzedu.testing import BearingModelContract
from ritzedu_journal import ShortJournal


class TestShortJournalContract(BearingModelContract):
    model = ShortJournal
    # a 100 mm journal, 40 mm long, 0.1 mm clearance (dimensionless in the contract rotor)
    parameters = {"diameter": 0.1, "length": 0.04, "clearance": 1e-4, "viscosity": 1.0, "load": 1.0,
                  "load_angle": 30.0}
