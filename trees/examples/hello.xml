<?xml version="1.0" encoding="UTF-8"?>
<!-- trees/examples/hello.yaml as BehaviorTree.CPP v4 XML (docs/tree-authoring.md,
     BehaviorTree.CPP XML): runs without the simulator and decides like hello.yaml.
       cargo run --release --bin bt-run -- trees/examples/hello.xml
     Times are milliseconds here (BehaviorTree.CPP), seconds of sim time in YAML; `bb.KEY`
     attributes of the main tree are its initial blackboard values (haul's extension). -->
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main" bb.attempts="2" bb.target="0.6;0.0;0.8;0;0;0">
    <Sequence name="mission">
      <Sleep msec="30"/>
      <Fallback name="choose_strategy">
        <SubTree ID="DryLift" tries="{attempts}"/>
        <SubTree ID="DryPush"/>
      </Fallback>
      <Check key="{strategy}" value="push"/>
    </Sequence>
  </BehaviorTree>

  <!-- Scripted stand-ins for the strategies; {@strategy} is the main tree's key. -->
  <BehaviorTree ID="DryLift">
    <RetryUntilSuccessful num_attempts="{tries}">
      <Sequence>
        <Scripted statuses="running;failure"/>
        <SetBlackboard output_key="{@strategy}" value="lift"/>
      </Sequence>
    </RetryUntilSuccessful>
  </BehaviorTree>

  <BehaviorTree ID="DryPush">
    <Sequence>
      <Scripted statuses="running;running;success"/>
      <SetBlackboard output_key="{@strategy}" value="push"/>
    </Sequence>
  </BehaviorTree>

  <TreeNodesModel>
    <Action ID="Scripted">
      <input_port name="statuses" type="haul::List">statuses returned tick by tick</input_port>
    </Action>
    <Condition ID="Check">
      <input_port name="key">the key compared</input_port>
      <input_port name="op" type="std::string" default="==">comparison</input_port>
      <input_port name="value">literal to compare with</input_port>
    </Condition>
  </TreeNodesModel>
</root>
