"""The shared training loop: accumulation gives the gradient of the batches' mean, steps and the schedule follow
grad_accum, an epoch's loss is per sample, clipping bounds the step, the deadline stops it, seeds reproduce."""

import time

import torch

from leapad_service.fitloop import Epoch, FitPlan, fit, seed_everything


def _problem(seed: int = 0) -> tuple[torch.nn.Linear, list[tuple[torch.Tensor, torch.Tensor]]]:
    seed_everything(seed, threads=1)
    model = torch.nn.Linear(3, 1)
    batches = [(torch.randn(n, 3), torch.randn(n, 1)) for n in (4, 4, 2, 4, 1)]
    return model, batches


def _each(batches: list, samples: int):
    """Every epoch laid out alike."""
    return lambda _: Epoch(batches, samples)


def _loss(model: torch.nn.Module):
    def loss(batch: tuple[torch.Tensor, torch.Tensor]) -> tuple[torch.Tensor, int]:
        x, y = batch
        return torch.nn.functional.mse_loss(model(x), y), len(x)
    return loss


def test_two_accumulated_batches_step_like_one_batch_of_their_mean_loss():
    model, batches = _problem()
    twin = torch.nn.Linear(3, 1)
    twin.load_state_dict(model.state_dict())
    first, second = batches[0], batches[1]
    fit(torch.optim.SGD(model.parameters(), lr=0.1), _each([first, second], 8), _loss(model),
        FitPlan(epochs=1, grad_accum=2))
    opt = torch.optim.SGD(twin.parameters(), lr=0.1)
    loss = (_loss(twin)(first)[0] + _loss(twin)(second)[0]) / 2
    loss.backward()
    opt.step()
    for a, b in zip(model.parameters(), twin.parameters()):
        assert torch.allclose(a, b, atol=1e-7)


def test_steps_reports_and_the_schedule_follow_grad_accum():
    model, batches = _problem()
    opt = torch.optim.SGD(model.parameters(), lr=1.0)
    sched = torch.optim.lr_scheduler.LambdaLR(opt, lambda step: 0.5 ** step)
    steps, epochs = [], []
    result = fit(opt, _each(batches, 15), _loss(model), FitPlan(epochs=2, grad_accum=2), scheduler=sched,
                 on_step=steps.append, on_epoch=epochs.append)
    assert result.steps == 6 and [p.step for p in steps] == [1, 2, 3, 4, 5, 6]  # 5 batches: 2 + 2 + 1 per epoch
    assert [p.epoch for p in steps] == [1, 1, 1, 2, 2, 2] and opt.param_groups[0]["lr"] == 0.5 ** 6
    assert steps[0].loss == sum(result.batch_losses[:2]) / 2
    assert [p.epoch for p in epochs] == [1, 2] and [p.loss for p in epochs] == result.epoch_losses
    sizes = [len(x) for x, _ in batches]
    per_sample = sum(v * n for v, n in zip(result.batch_losses[:5], sizes)) / 15
    assert result.epoch_losses[0] == round(per_sample, 4) and not result.stopped_early


def test_clipping_bounds_the_gradient_norm_of_a_step():
    model, batches = _problem()
    before = [p.detach().clone() for p in model.parameters()]
    fit(torch.optim.SGD(model.parameters(), lr=1.0), _each(batches[:1], 4),
        lambda b: (_loss(model)(b)[0] * 1e3, 4), FitPlan(epochs=1, clip_norm=0.01))
    moved = torch.cat([(p.detach() - q).flatten() for p, q in zip(model.parameters(), before)])
    assert 0 < float(moved.norm()) <= 0.01 + 1e-6


def test_a_passed_deadline_stops_after_the_batch_without_an_epoch_loss():
    model, batches = _problem()
    result = fit(torch.optim.SGD(model.parameters(), lr=0.1), _each(batches, 15), _loss(model),
                 FitPlan(epochs=3, grad_accum=2, deadline=time.perf_counter()))
    assert result.stopped_early and len(result.batch_losses) == 1 and result.steps == 0
    assert result.epoch_losses == []


def test_the_same_seed_gives_the_same_weights():
    runs = []
    for _ in range(2):
        model, batches = _problem(seed=7)
        fit(torch.optim.Adam(model.parameters(), lr=0.01), _each(batches, 15), _loss(model),
            FitPlan(epochs=2))
        runs.append(torch.cat([p.detach().flatten() for p in model.parameters()]))
    assert torch.equal(runs[0], runs[1])
