<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <Probe label="x"/>
  </BehaviorTree>
  <TreeNodesModel>
    <Action ID="Probe">
      <output_port name="label" type="std::string"/>
      <input_port name="statuses" type="int"/>
      <input_port name="colour"/>
    </Action>
  </TreeNodesModel>
</root>
