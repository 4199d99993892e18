<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <Sequence>
      <ReactiveSequnce>
        <AlwaysSuccess/>
      </ReactiveSequnce>
      <probe label="x"/>
    </Sequence>
  </BehaviorTree>
</root>
