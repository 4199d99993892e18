<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <StateMachine initial="a">
      <State name="a" on_success="b">
        <AlwaysSuccess/>
      </State>
      <State name="c" on_success="success" on_failure="failure"/>
      <Sequence/>
    </StateMachine>
  </BehaviorTree>
</root>
