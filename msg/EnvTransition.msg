# One step on `transition`: the result of the Command for `result.step_id` and the observation
# that follows it (`observation.step_id == result.step_id + 1`), in one message, so the learner
# waits for one message per step instead of two. The sim publishes the same two parts on
# `step_result` and `observation` too (for policy nodes, bags and tools); each topic is only
# serialized while something subscribes to it.
EnvStepResult result
EnvObservation observation
