<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <Sequence>
      <Action ID="Probe"/>
      <SetBlackboard value="1"/>
    </Sequence>
  </BehaviorTree>
</root>
